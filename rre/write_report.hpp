// rre --report FILE.html | FILE.md: one self-contained file per run for a reviewer
// (docs/levels-format.md "--report"): the provenance, a convergence plot per variable (|ΔV|
// against h, log-log, one curve per m, with the best estimate's uncertainty as its band), the
// triangle as a grid coloured by diagnosis, the best estimate, the GCI and the least-squares
// result side by side with their rules, and the warnings. The plot is gnuplot's SVG, inlined.
#pragma once

#include <cstdio>
#include <limits>

#include "best.hpp"
#include "escape.hpp"
#include "gci.hpp"
#include "lsq.hpp"
#include "report_plot.hpp"
#include "run_common.hpp"
#include "write_summary.hpp"

namespace rre::program {

// The colours of the diagnoses (a colour-blind-safe set: Okabe and Ito's palette, lightened).
inline const char* diagnosis_colour(Diagnosis diagnosis) {
    switch (diagnosis) {
        case Diagnosis::ok: return "#a6dba0";
        case Diagnosis::roundoff: return "#c7c7c7";
        case Diagnosis::oscillating: return "#f6c177";
        case Diagnosis::non_asymptotic: return "#fbe38e";
        case Diagnosis::divergent: return "#f4a3a8";
        case Diagnosis::undefined: return "#ffffff";
    }
    return "#ffffff";
}

struct ReportResult {
    std::string method, value, cell, order, verdict, rule;
};

// The gnuplot data and script of one variable's convergence plot: |V[g][m] - V[g-1][m]| against
// h[g], one block per m, and the best estimate's U as a dashed line.
template <class Real>
std::string convergence_svg(const std::string& var, const Prepared<Real>& prepared, const Triangle<Real>& triangle,
                            const BestEstimate<Real>& best) {
    using std::abs;
    std::string data, plots;
    int block = 0;
    const auto as_double = [](const Real& x) { return static_cast<long double>(x); };
    for (int m = 0; m <= triangle.top_m; ++m) {
        std::string lines;
        for (std::size_t g = 1; g < triangle.cells.size(); ++g) {
            if (static_cast<int>(triangle.cells[g].size()) <= m || static_cast<int>(triangle.cells[g - 1].size()) <= m)
                continue;
            const auto& a = triangle.cells[g][m].value;
            const auto& b = triangle.cells[g - 1][m].value;
            if (!a || !b) continue;
            const long double difference = abs(as_double(*a - *b)), h = as_double(prepared.h[g]);
            // Log axes in double: zeros and what double cannot hold are left out.
            if (!(difference >= std::numeric_limits<double>::min() && difference <= std::numeric_limits<double>::max()))
                continue;
            char line[96];
            std::snprintf(line, sizeof line, "%.10Le %.10Le\n", h, difference);
            lines += line;
        }
        if (lines.empty()) continue;
        data += lines + "\n\n";
        plots += std::string(plots.empty() ? "" : ", ") + "DATA index " + std::to_string(block++) +
                 " using 1:2 with linespoints pt 7 ps 0.6 lw 1.5 title 'm = " + std::to_string(m) + "'";
    }
    if (best.uncertainty) {
        const long double u = as_double(*best.uncertainty);
        if (u >= std::numeric_limits<double>::min() && u <= std::numeric_limits<double>::max()) {
            char text[64];
            std::snprintf(text, sizeof text, "%.10Le", u);
            plots += std::string(plots.empty() ? "" : ", ") + text +
                     " with lines dt 2 lw 2 lc rgb 'black' title 'U of the best estimate'";
        }
    }
    if (plots.empty()) return "";
    std::string label;
    for (const char c : var)  // a gnuplot single-quoted string: '' is a quote
        label += c == '\'' ? std::string("''") : std::string(1, c);
    const std::string script = "set terminal svg size 760,460 font 'sans,12' background rgb 'white'\n"
                               "set encoding utf8\nset logscale xy\nset format x '%g'\nset format y '10^{%L}'\n"
                               "set xlabel 'h'\nset ylabel '|V[g][m] - V[g-1][m]|'\nset grid\n"
                               "set key outside right top\nset title '" +
                               label + ": differences of successive levels' noenhanced\nplot " + plots + "\n";
    return gnuplot_svg(script, data);
}

template <class Real>
std::string write_report(const Options& options, const levels::LevelsTable& table, const WorkingType& type) {
    using levels::html_text;
    const Prepared<Real> prepared = prepare<Real>(options, table);
    const bool html = options.report_markdown == false;
    const std::size_t G = prepared.h.size();
    std::vector<std::string> warnings;
    if (!type.rounding_note.empty()) warnings.push_back(type.rounding_note);
    std::string body;
    const auto heading = [&](const std::string& text, int level) {
        if (html) return "<h" + std::to_string(level) + ">" + html_text(text) + "</h" + std::to_string(level) + ">\n";
        return std::string(static_cast<std::size_t>(level), '#') + " " + levels::markdown_cell(text) + "\n\n";
    };
    const auto paragraph = [&](const std::string& text) {
        return html ? "<p>" + html_text(text) + "</p>\n" : levels::markdown_cell(text) + "\n\n";
    };
    std::string epsilons;
    for (std::size_t v = 0; v < prepared.vars.size(); ++v)
        epsilons += (v ? ", " : "") + prepared.text(prepared.settings_for(v).input_epsilon);
    const std::string settings = settings_line(options, prepared, epsilons);
    body += heading("Provenance", 2);
    if (html)
        body += "<pre class=\"provenance\">" + html_text(levels::without_line_breaks(provenance<Real>(options, type))) + "\n" +
                html_text(levels::without_line_breaks(input_line(table, type, prepared))) + "\n" +
                html_text(levels::without_line_breaks(settings)) + "</pre>\n";
    else
        body += "```\n" + levels::without_line_breaks(provenance<Real>(options, type)) + "\n" +
                levels::without_line_breaks(input_line(table, type, prepared)) + "\n" + levels::without_line_breaks(settings) +
                "\n```\n\n";

    for (std::size_t v = 0; v < prepared.vars.size(); ++v) {
        const std::string& var = options.vars[v];
        const Triangle<Real> triangle = triangle_of(prepared, v, true);
        const Triangle<Real> blind = triangle_of(prepared, v, false);
        const BestEstimate<Real> best = best_estimate(blind, prepared.settings_for(v));
        body += heading("Variable " + var, 2);

        // The three results side by side.
        std::vector<ReportResult> results;
        {
            ReportResult r{"best estimate (rre --best)", "", "", "", "", ""};
            if (best.abstained) {
                r.value = "abstains";
                r.verdict = best.reason;
                warnings.push_back(var + ": the best estimate abstains: " + best.reason);
            } else {
                r.value = best.uncertainty ? value_with_uncertainty(*best.value, *best.uncertainty, prepared.digits)
                                           : prepared.text(best.value);
                r.cell = prepared.level_label + " = " + prepared.np[best.g] + ", m = " + std::to_string(best.m);
                r.order = "p_m = " + short_number(best.p_m) + ", p_U = " + short_number(best.p_U);
                r.verdict = best.kind.empty() ? std::string(diagnosis_name(blind.cells[best.g][best.m].diagnosis))
                                              : best.kind + " estimate: " + best_kind_note(best.kind);
            }
            r.rule = "Among the ok cells whose coarser neighbour is ok too (or has one difference) and the "
                     "pre-asymptotic cells with p_m/2 <= p_U <= 2 p_m whose departure shrinks, the one with the smallest "
                     "U = F_s |V[g][m] - V[g-1][m]| / (r^p_m - 1) + noise (F_s = 1.25, 3 with one difference, Xing and "
                     "Stern's factor when pre-asymptotic) that no finer value of its column contradicts; else a constant "
                     "sequence's finest value, or a two-level estimate (F_s = 3); abstain when there is none.";
            results.push_back(r);
        }
        if (G >= 3) {
            const std::size_t i1 = G - 1;
            const GciReport<Real> g = celik_gci(prepared.h[i1], prepared.h[i1 - 1], prepared.h[i1 - 2], prepared.vars[v][i1],
                                                prepared.vars[v][i1 - 1], prepared.vars[v][i1 - 2]);
            ReportResult r{"GCI (rre --gci)", "", "", "", "", ""};
            r.value = g.gci_fine21_absolute
                          ? value_with_uncertainty(prepared.vars[v][i1], *g.gci_fine21_absolute, prepared.digits)
                          : prepared.value_text(v, i1) + " ± NA";
            r.cell = prepared.level_label + " = " + prepared.np[i1] + ", " + prepared.np[i1 - 1] + ", " + prepared.np[i1 - 2];
            r.order = "p = " + short_number(g.p);
            r.verdict = g.convergence + (g.note.empty() ? "" : ": " + g.note);
            r.rule = "Celik et al. (2008): the apparent order p of the finest three levels, and the band "
                     "1.25 |phi2 - phi1| / (r21^p - 1) on the finest value phi1.";
            if (!g.note.empty()) warnings.push_back(var + ": GCI: " + g.note);
            results.push_back(r);
        } else {
            warnings.push_back(var + ": GCI: needs three levels");
        }
        // With the formal order (--p0) three levels suffice, as for rre --lsq.
        if (G >= (options.p0_given ? 3u : 4u)) {
            const LsqReport<Real> l = eca_hoekstra(
                prepared.h, prepared.vars[v],
                options.p0_given ? std::optional<Real>(option_value<Real>("p0", options.p0)) : std::nullopt);
            ReportResult r{"least squares (rre --lsq)", "", "", "", "", ""};
            r.value = l.uncertainty ? value_with_uncertainty(prepared.vars[v][G - 1], *l.uncertainty, prepared.digits)
                                    : prepared.value_text(v, G - 1) + " ± NA";
            r.cell = prepared.level_label + " = " + prepared.np[G - 1] + ", all " + std::to_string(G) + " levels";
            r.order = "p = " + (l.p_established ? short_number(l.p) : std::string("NA"));
            r.verdict = l.note.empty() ? lsq_fit_name(l.fit) + std::string(" fit; ") + l.branch : l.note;
            r.rule = "Eca and Hoekstra (2014): least-squares fits of the error expansion to all levels, the band "
                     "F_s epsilon + sigma + deviation on the finest value.";
            if (!l.note.empty()) warnings.push_back(var + ": least squares: " + l.note);
            results.push_back(r);
        } else {
            warnings.push_back(var + ": least squares: needs four levels (three with --p0)");
        }
        body += heading("Results", 3);
        const char* rows[] = {"value ± U", "cell", "order", "verdict", "rule"};
        if (html) {
            body += "<table class=\"results\">\n<tr><th></th>";
            for (const auto& r : results) body += "<th>" + html_text(r.method) + "</th>";
            body += "</tr>\n";
            for (int k = 0; k < 5; ++k) {
                body += "<tr><th>" + std::string(rows[k]) + "</th>";
                for (const auto& r : results) {
                    const std::string* cell[] = {&r.value, &r.cell, &r.order, &r.verdict, &r.rule};
                    body += std::string(k == 0 ? "<td class=\"value\">" : k == 4 ? "<td class=\"rule\">" : "<td>") +
                            html_text(*cell[k]) + "</td>";
                }
                body += "</tr>\n";
            }
            body += "</table>\n";
        } else {
            body += "| |";
            for (const auto& r : results) body += " " + levels::markdown_cell(r.method) + " |";
            body += "\n|---|";
            for (std::size_t k = 0; k < results.size(); ++k) body += "---|";
            body += "\n";
            for (int k = 0; k < 5; ++k) {
                body += "| " + std::string(rows[k]) + " |";
                for (const auto& r : results) {
                    const std::string* cell[] = {&r.value, &r.cell, &r.order, &r.verdict, &r.rule};
                    body += " " + levels::markdown_cell(*cell[k]) + " |";
                }
                body += "\n";
            }
            body += "\n";
        }

        body += heading("Convergence", 3);
        // The ids of gnuplot's SVG made unique per plot, so that two plots on one page do not share them.
        std::string svg = convergence_svg(var, prepared, triangle, best);
        for (const std::string id : {"gpPt", "gpDot", "gnuplot_plot_", "gnuplot_canvas", "greybox", "textbox"}) {
            const std::string unique = "v" + std::to_string(v) + "_" + id;
            for (std::size_t at = svg.find(id); at != std::string::npos; at = svg.find(id, at + unique.size()))
                svg.replace(at, id.size(), unique);
        }
        // No blank line inside: a blank line would end the HTML block of a Markdown page.
        for (std::size_t at = svg.find("\n\n"); at != std::string::npos; at = svg.find("\n\n", at)) svg.erase(at, 1);
        while (!svg.empty() && svg.back() == '\n') svg.pop_back();
        if (svg.empty())
            body += paragraph("No difference of successive levels to plot (every difference is zero).");
        else
            body += "<figure class=\"plot\">\n" + svg + "\n</figure>\n" + (html ? "" : "\n");

        body += heading("The triangle, by diagnosis", 3);
        if (html) {
            body += "<table class=\"triangle\">\n<tr><th>" + html_text(prepared.level_label) + "</th>";
            for (int m = 0; m <= triangle.top_m; ++m) body += "<th>m = " + std::to_string(m) + "</th>";
            body += "</tr>\n";
            for (std::size_t g = 0; g < triangle.cells.size(); ++g) {
                body += "<tr><th>" + html_text(prepared.np[g]) + "</th>";
                for (int m = 0; m <= triangle.top_m; ++m) {
                    if (m >= static_cast<int>(triangle.cells[g].size())) {
                        body += "<td class=\"empty\"></td>";
                        continue;
                    }
                    const Cell<Real>& cell = triangle.cells[g][static_cast<std::size_t>(m)];
                    const bool chosen = !best.abstained && best.g == static_cast<int>(g) && best.m == m;
                    body += "<td style=\"background:" + std::string(diagnosis_colour(cell.diagnosis)) + "\"" +
                            (chosen ? " class=\"chosen\"" : "") + " title=\"" +
                            html_text(prepared.text(cell.value)) + "\">" + diagnosis_name(cell.diagnosis) +
                            (chosen ? " ★" : "") + "</td>";
                }
                body += "</tr>\n";
            }
            body += "</table>\n<p class=\"legend\">";
            for (const Diagnosis d : {Diagnosis::ok, Diagnosis::non_asymptotic, Diagnosis::oscillating,
                                      Diagnosis::divergent, Diagnosis::roundoff, Diagnosis::undefined})
                body += "<span style=\"background:" + std::string(diagnosis_colour(d)) + "\">" + diagnosis_name(d) +
                        "</span> ";
            body += "★ the best estimate's cell. NA: not enough differences to judge.</p>\n";
        } else {
            body += "| " + levels::markdown_cell(prepared.level_label) + " |";
            for (int m = 0; m <= triangle.top_m; ++m) body += " m = " + std::to_string(m) + " |";
            body += "\n|---|";
            for (int m = 0; m <= triangle.top_m; ++m) body += "---|";
            body += "\n";
            for (std::size_t g = 0; g < triangle.cells.size(); ++g) {
                body += "| " + levels::markdown_cell(prepared.np[g]) + " |";
                for (int m = 0; m <= triangle.top_m; ++m) {
                    if (m >= static_cast<int>(triangle.cells[g].size())) {
                        body += " |";
                        continue;
                    }
                    const bool chosen = !best.abstained && best.g == static_cast<int>(g) && best.m == m;
                    body += std::string(" ") + diagnosis_name(triangle.cells[g][static_cast<std::size_t>(m)].diagnosis) +
                            (chosen ? " ★" : "") + " |";
                }
                body += "\n";
            }
            body += "\n★ the best estimate's cell.\n\n";
        }
    }
    body += heading("Warnings", 2);
    for (const auto& note : prepared.notes) warnings.push_back("input: " + note);
    if (warnings.empty()) {
        body += paragraph("None.");
    } else if (html) {
        body += "<ul class=\"warnings\">\n";
        for (const auto& w : warnings) body += "<li>" + html_text(levels::without_line_breaks(w)) + "</li>\n";
        body += "</ul>\n";
    } else {
        for (const auto& w : warnings) body += "- " + levels::markdown_cell(w) + "\n";
        body += "\n";
    }

    std::string vars;
    for (const auto& var : options.vars) vars += (vars.empty() ? "" : ", ") + var;
    const std::string title = "rre report: " + vars;
    if (!html) return "<!-- " + levels::html_comment(provenance<Real>(options, type)) + " -->\n\n# " +
                      levels::markdown_cell(title) + "\n\n" + body;
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<!-- " +
           levels::html_comment(provenance<Real>(options, type)) + " -->\n<title>" + html_text(title) +
           "</title>\n<style>\n"
           "body { font-family: sans-serif; max-width: 1100px; margin: 1.5em auto; padding: 0 1em; color: #222; }\n"
           "pre.provenance { background: #f4f4f4; padding: 0.6em; white-space: pre-wrap; word-break: break-all; "
           "font-size: 85%; }\n"
           "table { border-collapse: collapse; margin: 0.5em 0; }\n"
           "th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }\n"
           "table.results td.value { font-family: monospace; font-size: 110%; }\n"
           "table.results td.rule { font-size: 85%; color: #444; max-width: 22em; }\n"
           "table.triangle td { font-size: 80%; text-align: center; }\n"
           "table.triangle td.chosen { outline: 3px solid #000; }\n"
           "table.triangle td.empty { border: none; }\n"
           "p.legend span { padding: 0.1em 0.4em; border: 1px solid #bbb; }\n"
           "figure.plot { margin: 0.5em 0; }\n"
           "</style>\n</head>\n<body>\n<h1>" +
           html_text(title) + "</h1>\n" + body + "</body>\n</html>\n";
}

}  // namespace rre::program
