// table2: Table 2 of da Silva et al. (2022), CPU times per level for case I: the psi solve, the
// psi_mean quadrature and the RRE. Machine-dependent: it is filled from the pipeline's own binary128
// case I run and is not one of the deterministic, committed artifacts (the Makefile keeps it out
// of `make check`'s comparison; .gitignore ignores it).
//
//   table2 --timing data/timing/solver_case1_float128.txt [--rre-timing data/timing/rre_timing.txt]
//          --txt paper/tables/table2.txt --tex paper/tables/table2.tex
//
// --timing: the timing file `solver --case I ... --precision float128 --timing FILE` writes
// beside its levels file (columns case precision Np h cpu_psi_s cpu_psi_mean_s ...): the CPU
// seconds of the field's solve (particles, assembly, TDMA) and of the trapezoid rule for psi_mean
// per level, medians of batches where a level is short (the file's comments say which).
// --rre-timing: the work_precision program's per-level RRE times (columns case precision Np
// cpu_rre_s): the RRE of psi(1/2) and psi_mean over the levels up to Np, by the rre library
// in-process; its case I, float128 rows are used. Without it the RRE column is NA, and says why.
// Both files' comment lines (machine, load, repeat rule) are copied into the text twin's comments; the
// LaTeX table keeps the machine line and points to the twin.
// It never invents a number.
#include <map>
#include <string>
#include <vector>

#include "report_number.hpp"
#include "errors.hpp"
#include "layout.hpp"
#include "levels_file.hpp"
#include "options.hpp"
#include "program.hpp"
#include "table_io.hpp"

namespace {

// Rows of a timing table for case I in binary128: every row must be, or the file is not Table 2's.
void require_case1_float128(const levels::LevelsTable& table, std::size_t row) {
    const std::string& which = table.rows[row][table.column_index("case")];
    const std::string& precision = table.rows[row][table.column_index("precision")];
    if (which != "I" || precision != "float128")
        throw levels::InputError(table.source, table.row_lines[row],
                                 "case " + which + " in " + precision +
                                     ": Table 2 is case I in binary128 (give the timing of the float128 case I run)");
}

// cpu_rre_s by Np, from the case I float128 rows of the work_precision program's RRE timing.
std::map<std::string, std::string> rre_times(const levels::LevelsTable& table) {
    std::map<std::string, std::string> times;
    const std::size_t c = table.column_index("case"), p = table.column_index("precision"),
                      np = table.column_index("Np"), t = table.column_index("cpu_rre_s");
    for (const auto& row : table.rows)
        if (row[c] == "I" && row[p] == "float128") times[row[np]] = row[t];
    if (times.empty())
        throw levels::InputError(table.source, 0, "no case I float128 rows (the RRE timing of the pipeline's case I run)");
    return times;
}

std::string trimmed(const std::string& line) { return line.empty() || line[0] != ' ' ? line : line.substr(1); }

std::string truncated(const std::string& number, std::size_t digits) {
    return report::scientific_truncated(report::decimal_or_throw(number, "a table cell"), digits);
}
std::string rounded(const std::string& number, std::size_t digits) {
    return report::scientific_rounded(report::decimal_or_throw(number, "a table cell"), digits);
}

int body(const std::vector<std::string>& arguments) {
    std::string timing, rre_timing;
    report::TableFiles files;
    cli::Options options("table2", "usage: table2 --timing FILE [--rre-timing FILE] --txt FILE --tex FILE",
                         "Table 2: CPU times per level for case I, from the pipeline's own binary128 run.");
    options.text("timing", timing, "FILE", "the binary128 case I run's timing file (solver --timing)")
        .text("rre-timing", rre_timing, "FILE", "the work_precision program's RRE times per level")
        .require("timing");
    files.declare(options);
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    files.open();  // both outputs checked before the work

    const std::string& source = timing;
    const levels::LevelsTable table = levels::read_levels_file(source);
    const std::size_t np_column = table.column_index("Np"), h_column = table.column_index("h");
    std::vector<std::size_t> time_index;
    for (const char* name : {"cpu_psi_s", "cpu_psi_mean_s"}) time_index.push_back(table.column_index(name));
    std::map<std::string, std::string> rre;
    levels::LevelsTable rre_table;
    if (!rre_timing.empty()) {
        rre_table = levels::read_levels_file(rre_timing);
        rre = rre_times(rre_table);
    }

    std::vector<std::vector<std::string>> rows;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const auto& row = table.rows[r];
        require_case1_float128(table, r);
        char* end = nullptr;
        const long Np = std::strtol(row.cell(np_column).c_str(), &end, 10);
        if (end == row.cell(np_column).c_str() || *end != '\0' || Np <= 0)
            throw levels::InputError(source, table.row_lines[r], "Np '" + row[np_column] + "' is not a positive integer");
        std::vector<std::string> cells{std::to_string(Np + 1)};
        try {
            cells.push_back(truncated(row[h_column], 3));
            for (std::size_t i = 0; i < 2; ++i) {
                const std::string text = row[time_index[i]];
                cells.push_back(text == "NA" ? "NA" : rounded(text, 3));
            }
            std::string rre_text = "NA";
            if (!rre.empty()) {
                const auto found = rre.find(row[np_column]);
                if (found == rre.end())
                    throw levels::InputError(rre_timing, 0, "no RRE time for Np = " + row[np_column] +
                                                                " (pair it with the same run's timing file)");
                rre_text = found->second;
            }
            cells.push_back(rre_text == "NA" ? "NA" : rounded(rre_text, 3));
        } catch (const std::invalid_argument& error) {
            throw levels::InputError(source, table.row_lines[r], error.what());
        }
        rows.push_back(cells);
    }

    const std::string provenance =
        "table2 --timing " + timing + (rre_timing.empty() ? "" : " --rre-timing " + rre_timing);
    std::vector<std::string> comments{
        "Table 2 of da Silva et al. (2022): CPU time of the solutions of case I, in seconds.",
        "Machine-dependent: not a deterministic artifact, not committed. Times rounded to 3 digits; h truncated.",
        "cpu_psi: the field (particles, assembly, TDMA); cpu_psi_mean: the trapezoid rule; cpu_rre: "
        "the RRE of psi(1/2) and psi_mean (known orders, Eq. 33) over the levels up to this one",
    };
    std::vector<std::string> notes;
    if (rre_timing.empty()) {
        comments.push_back("cpu_rre NA: no RRE timing given (--rre-timing, the work_precision program's output)");
        notes.push_back("RRE times not given: NA.");
    }
    // The runs' own header lines (commands, CPU, load) go to the text twin in full; the LaTeX
    // table keeps the machine line and points to the twin for the rest.
    std::string machine;
    for (const levels::LevelsTable* t : {&table, static_cast<const levels::LevelsTable*>(&rre_table)})
        for (const auto& line : t->comments) {
            comments.push_back("timing: " + trimmed(line));
            if (machine.empty() && trimmed(line).rfind("CPU:", 0) == 0) machine = trimmed(line);
        }
    if (!machine.empty()) notes.push_back(report::latex_escape(machine) + ".");
    notes.push_back("Machine-dependent. The runs' commands and timing method: the header of the text twin, "
                    "\\texttt{" + report::latex_escape(files.txt) + "}.");
    report::TextTable twin(provenance, {"N_t", "h", "cpu_psi", "cpu_psi_mean", "cpu_rre"});
    twin.comments(comments);
    for (const auto& row : rows) twin.row(row);
    const std::string latex = report::latex_table(
        {provenance, "Machine-dependent, not committed."},
        "CPU time (seconds) of the solutions of case~I: solve of $\\psi$, $\\psi_{\\mathrm{mean}}$ and RRE.",
        "tab:table2", "\\small", "rllll",
        {"$N_t$", "$h$", "CPU time ($\\psi$)", "CPU time ($\\psi_{\\mathrm{mean}}$)", "CPU time (RRE)"}, rows, notes);
    files.write(twin.text(), latex);
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("table2", argc, argv, body); }
