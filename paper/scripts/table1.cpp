// table1: Table 1 of da Silva et al. (2022), the discretization error modulus |E| of psi(1/2)
// with known-order RRE for case I (cubic spline): one row per level h, one column per
// extrapolation m = 0 .. 10, cells truncated to three significant digits as the paper prints them,
// NA where the extrapolation triangle has no value.
//
//   table1 --rre data/rre/case1_cubic_mid_known.txt --txt paper/tables/table1.txt --tex paper/tables/table1.tex
#include <string>
#include <vector>

#include "report_number.hpp"
#include "errors.hpp"
#include "layout.hpp"
#include "options.hpp"
#include "program.hpp"
#include "rre_output.hpp"
#include "table_io.hpp"

namespace {

// The paper prints m = 0 .. 10 and three significant digits, cut (the cells above 1e-26, which
// binary128 round-off cannot touch, all equal the exact values cut, none rounded).
constexpr int last_m = 10;
constexpr std::size_t digits = 3;

int body(const std::vector<std::string>& arguments) {
    std::string rre_path;
    report::TableFiles files;
    cli::Options options("table1", "usage: table1 --rre FILE --txt FILE --tex FILE",
                         "Table 1: |E| of psi(1/2), case I, known-order RRE, truncated to 3 digits.");
    options.text("rre", rre_path, "FILE", "rre output of case I psi_mid, known orders, with --exact-column")
        .require("rre");
    files.declare(options);
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    files.open();  // both outputs checked before the work

    const report::RreOutput table = report::RreOutput::read(rre_path);
    if (!table.has_column("abs_error"))
        throw levels::InputError(rre_path, 0, "no column 'abs_error' (run rre with --orders known --exact-column exact_mid)");
    const auto cut = [&](const std::string& text, long Np, int m) {
        try {
            return report::scientific_truncated(report::decimal_or_throw(text, "Np = " + std::to_string(Np) + ", m = " +
                                                                                   std::to_string(m)),
                                                digits);
        } catch (const std::invalid_argument& error) {
            throw levels::InputError(rre_path, 0, error.what());
        }
    };

    std::vector<std::string> columns{"h"};
    for (int m = 0; m <= last_m; ++m) columns.push_back("m" + std::to_string(m));
    report::TextTable twin("table1 --rre " + rre_path, columns);
    twin.comments({
        "Table 1 of da Silva et al. (2022): discretization error modulus |E| of psi(1/2) with RRE for case I.",
        "Known orders p_m = 2 + 2m (Eq. 33-34); |E| = |Psi(1/2) - psi_{g,m}|. Cells truncated (not rounded) to 3",
        "significant digits, as the paper prints them; NA: no value at this (h, m), row g (g = 1 for h = 1/8)",
        "holding m = 0 .. g-1. Column mK is m = K. Input: " + table.table().provenance(),
    });
    std::vector<std::vector<std::string>> tex_rows;
    for (const long Np : table.levels()) {
        const std::string* h = table.text(Np, 0, "h");
        if (!h) throw levels::InputError(rre_path, 0, "no row m = 0 at Np = " + std::to_string(Np));
        std::vector<std::string> row{cut(*h, Np, 0)};
        for (int m = 0; m <= last_m; ++m) {
            const std::string* e = table.text(Np, m, "abs_error");
            row.push_back(!e || report::is_na(*e) ? "NA" : cut(*e, Np, m));
        }
        tex_rows.push_back(row);
        twin.row(row);
    }

    std::vector<std::string> header{"$h$"};
    for (int m = 0; m <= last_m; ++m) header.push_back("$m=" + std::to_string(m) + "$");
    const std::string latex = report::latex_table(
        {"table1 --rre " + rre_path, "Generated; do not edit."},
        "Discretization error modulus $|E|$ of $\\psi(1/2)$ with RRE (known orders) for case~I, cubic spline, "
        "binary128. Cells truncated to three significant digits as in the paper; NA: no extrapolation at "
        "this $(h, m)$.",
        "tab:table1", "\\scriptsize\\setlength{\\tabcolsep}{2.5pt}", "l*{" + std::to_string(last_m + 1) + "}{l}", header,
        tex_rows);
    files.write(twin.text(), latex);
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("table1", argc, argv, body); }
