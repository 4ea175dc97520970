// rre --gci: the three-grid procedure of Celik et al. (2008) on every three successive levels of
// every --var (gci.hpp). As a table (text, csv, json: one row per variable and triplet) or as
// Markdown or LaTeX (one block of quantity, value, meaning per variable and triplet).
#pragma once

#include "gci.hpp"
#include "format/escape.hpp"
#include "escape.hpp"
#include "run_common.hpp"
#include "write_summary.hpp"

namespace rre::program {

struct ReportLine {
    std::string quantity, value, meaning;
};

// A number in LaTeX: 1.5e-01 as $1.5\times10^{-1}$ would change its digits; keep the digits,
// in math mode, and leave NA and words as text.
inline std::string latex_value(const std::string& value) {
    const levels::NumberSyntax syntax = levels::scan_number(value);
    if (!syntax.valid) return "\\texttt{" + levels::latex_escape(value) + "}";
    return "$" + value + "$";
}

// "Np", or "level" for a file without one: what N1, N2, N3 count.
template <class Real>
std::string label_of(const Prepared<Real>& prepared) {
    return prepared.level_label == "Np" ? "N" : prepared.level_label;
}

// The report of one triplet: grids 1 (finest) .. 3 are levels i1 > i2 > i3.
template <class Real>
std::vector<ReportLine> gci_lines(const Prepared<Real>& prepared, const std::string& var, std::size_t v,
                                  std::size_t i1) {
    const std::size_t i2 = i1 - 1, i3 = i1 - 2;
    const std::vector<Real>& phi = prepared.vars[v];
    const GciReport<Real> r = celik_gci(prepared.h[i1], prepared.h[i2], prepared.h[i3], phi[i1], phi[i2], phi[i3]);
    auto num = [&](const Real& x) { return prepared.text(x); };
    const std::string& label = prepared.level_label;
    std::vector<ReportLine> lines = {
        {"var", var, "column of the levels file"},
        {"N1", prepared.np[i1], label + " of grid 1 (the finest of the three)"},
        {"N2", prepared.np[i2], label + " of grid 2"},
        {"N3", prepared.np[i3], label + " of grid 3"},
        {"h1", prepared.spacing_text_of(i1), "grid size"},
        {"h2", prepared.spacing_text_of(i2), "grid size"},
        {"h3", prepared.spacing_text_of(i3), "grid size"},
        {"r21", num(r.r21), "h2/h1"},
        {"r32", num(r.r32), "h3/h2"},
        {"phi1", prepared.value_text(v, i1), "solution on grid 1"},
        {"phi2", prepared.value_text(v, i2), "solution on grid 2"},
        {"phi3", prepared.value_text(v, i3), "solution on grid 3"},
        {"eps21", num(r.eps21), "phi2 - phi1"},
        {"eps32", num(r.eps32), "phi3 - phi2"},
        {"R", prepared.text(r.ratio_R), "eps21/eps32"},
        {"convergence", r.convergence, "monotone (0 < R < 1), oscillatory (R < 0), divergent, zero-difference"},
        {"p", prepared.text(r.p), "apparent order, step 3"},
        {"iterations", std::to_string(r.iterations), "fixed-point iterations for p"},
        {"phi_ext21", prepared.text(r.phi_ext21), "extrapolated value from grids 1, 2 (step 4)"},
        {"phi_ext32", prepared.text(r.phi_ext32), "extrapolated value from grids 2, 3"},
        {"e_a21", prepared.text(r.e_a21), "approximate relative error |eps21/phi1|"},
        {"e_ext21", prepared.text(r.e_ext21), "extrapolated relative error"},
        {"GCI_fine21", prepared.text(r.gci_fine21), "1.25 e_a21/(r21^p - 1), relative"},
        {"GCI_fine32", prepared.text(r.gci_fine32), "1.25 e_a32/(r32^p - 1), relative"},
        {"GCI_fine21_abs", prepared.text(r.gci_fine21_absolute), "1.25 |eps21|/(r21^p - 1)"},
        {"asymptotic_ratio", prepared.text(r.asymptotic_ratio), "GCI_fine32/(r21^p GCI_fine21), near 1 if asymptotic"},
        {"u_num", prepared.text(r.u_num), "GCI_fine21_abs/1.15 (V&V 20 reading of the GCI as U95)"},
    };
    if (prepared.with_exact()) {
        const Real exact = prepared.exacts[v][i1];
        lines.push_back({"E1", num(Real(exact - r.phi1)), "exact - phi1"});
        std::optional<Real> e_ext;
        if (r.phi_ext21) e_ext = finite_or_na(Real(exact - *r.phi_ext21));
        lines.push_back({"E_ext21", prepared.text(e_ext), "exact - phi_ext21"});
    }
    lines.push_back({"note", r.note.empty() ? std::string("NA") : r.note, "why p is NA, if it is"});
    return lines;
}

template <class Real>
std::string write_gci(const Options& options, const levels::LevelsTable& table, const WorkingType& type) {
    const Prepared<Real> prepared = prepare<Real>(options, table);
    const std::size_t G = prepared.h.size();
    std::vector<std::vector<ReportLine>> reports;
    for (std::size_t v = 0; v < prepared.vars.size(); ++v)
        for (std::size_t i1 = 2; i1 < G; ++i1) reports.push_back(gci_lines(prepared, options.vars[v], v, i1));

    const std::string title = "GCI by the three-grid procedure of Celik et al. (2008), J. Fluids Eng. 130, 078001, "
                              "on every three successive levels";
    const std::string head = provenance<Real>(options, type);
    if (options.summary()) {
        // The finest three levels of each variable: phi1 with its GCI as the band.
        std::string out;
        for (std::size_t v = 0; v < prepared.vars.size(); ++v) {
            const std::size_t i1 = G - 1;
            const Real& phi1 = prepared.vars[v][i1];
            const GciReport<Real> r = celik_gci(prepared.h[i1], prepared.h[i1 - 1], prepared.h[i1 - 2], phi1,
                                                prepared.vars[v][i1 - 1], prepared.vars[v][i1 - 2]);
            const std::string levels_text = prepared.level_label + " = " + prepared.np[i1] + ", " + prepared.np[i1 - 1] +
                                            ", " + prepared.np[i1 - 2];
            if (r.gci_fine21_absolute)
                out += options.vars[v] + " = " + value_with_uncertainty(phi1, *r.gci_fine21_absolute, prepared.digits) +
                       " (GCI, " + levels_text + ", p = " + short_number(r.p) + ", " + r.convergence + ")\n";
            else
                out += options.vars[v] + " = " + prepared.value_text(v, i1) + " ± NA (GCI, " + levels_text + ", " +
                       r.convergence + (r.note.empty() ? "" : ": " + r.note) + ")\n";
        }
        return out;
    }
    switch (options.format) {
        case OutputFormat::markdown: {
            using levels::markdown_cell;
            std::string out = "<!-- " + levels::html_comment(head) + " -->\n<!-- " +
                              levels::html_comment(input_line(table, type, prepared)) + " -->\n\n**" + title + "**\n";
            for (const auto& lines : reports) {
                out += "\n*" + markdown_cell(lines[0].value + ", grids " + label_of(prepared) + " = " + lines[1].value +
                                              ", " + lines[2].value + ", " + lines[3].value) +
                       "*\n\n| quantity | value | meaning |\n|---|---|---|\n";
                for (const auto& line : lines)
                    out += "| `" + line.quantity + "` | " + markdown_cell(line.value) + " | " +
                           markdown_cell(line.meaning) + " |\n";
            }
            return out;
        }
        case OutputFormat::latex: {
            std::string out = "% " + levels::latex_comment(head) + "\n% " +
                              levels::latex_comment(input_line(table, type, prepared)) + "\n";
            for (const auto& lines : reports) {
                out += "\\begin{tabular}{lll}\n\\hline\n\\multicolumn{3}{l}{" + levels::latex_escape(title) + ": " +
                       levels::latex_escape(lines[0].value + ", " + label_of(prepared) + " = " + lines[1].value + ", " + lines[2].value + ", " +
                                            lines[3].value) +
                       "}\\\\\n\\hline\nquantity & value & meaning\\\\\n\\hline\n";
                for (const auto& line : lines)
                    out += "\\texttt{" + levels::latex_escape(line.quantity) + "} & " + latex_value(line.value) + " & " +
                           levels::latex_escape(line.meaning) + "\\\\\n";
                out += "\\hline\n\\end{tabular}\n";
            }
            return out;
        }
        default: {
            std::vector<std::string> columns;
            for (const auto& line : reports.front()) columns.push_back(line.quantity);
            levels::LevelsWriter writer(head, columns);
            writer.name_columns({"var", "convergence"});
            writer.comment(input_line(table, type, prepared));
            writer.comment(title + "; grid 1 is the finest of each three");
            for (const auto& lines : reports) {
                std::vector<std::string> row;
                for (const auto& line : lines) row.push_back(line.value);
                writer.row(row);
            }
            return writer.render(table_format(options.format));
        }
    }
}

}  // namespace rre::program
