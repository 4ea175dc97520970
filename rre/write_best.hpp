// rre --best: one row per --var, the best estimate and its uncertainty, or an abstention
// (best.hpp, docs/levels-format.md "--best").
#pragma once

#include "best.hpp"
#include "run_common.hpp"
#include "write_summary.hpp"

namespace rre::program {

template <class Real>
std::string write_best(const Options& options, const levels::LevelsTable& table, const WorkingType& type) {
    using std::abs;
    const Prepared<Real> prepared = prepare<Real>(options, table);
    const bool with_error = prepared.with_exact();
    std::vector<std::string> columns{"var", prepared.level_label, "h", "m", "value", "uncertainty", "F_s", "p_m", "p_U",
                                     "error_estimate", "noise", "diagnosis"};
    if (with_error) columns.insert(columns.end(), {"error", "abs_error"});
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> notes, noise_lines, summary;
    std::string epsilons;
    for (std::size_t v = 0; v < prepared.vars.size(); ++v) {
        // The choice never sees the exact solution: it only adds the error columns.
        const Triangle<Real> triangle = triangle_of(prepared, v, false);
        const BestEstimate<Real> best = best_estimate(triangle, prepared.settings_for(v));
        epsilons += (v ? ", " : "") + prepared.text(prepared.settings_for(v).input_epsilon);
        noise_lines.push_back(noise_line(options.vars[v], triangle));
        std::vector<std::string> row{options.vars[v]};
        if (best.abstained) {
            row.insert(row.end(), {"NA", "NA", "NA", "NA", "NA", "NA", "NA", "NA", "NA", "NA", "abstain"});
            notes.push_back(options.vars[v] + ": abstain: " + best.reason);
            summary.push_back(options.vars[v] + ": no estimate the data back (abstain: " + best.reason + ")");
        } else {
            const std::string diagnosis =
                best.kind.empty() ? std::string(diagnosis_name(triangle.cells[best.g][best.m].diagnosis)) : best.kind;
            summary.push_back(options.vars[v] + " = " +
                              (best.uncertainty ? value_with_uncertainty(*best.value, *best.uncertainty, prepared.digits)
                                                : prepared.text(best.value) + " ± NA") +
                              " (" + prepared.level_label + " = " + prepared.np[best.g] + ", m = " +
                              std::to_string(best.m) + ", p = " + short_number(best.p_U ? best.p_U : best.p_m) + ", " +
                              diagnosis + ")");
            // m = 0 is an input value: its own text.
            row.insert(row.end(), {prepared.np[best.g], prepared.spacing_text_of(best.g), std::to_string(best.m),
                                   best.m == 0 ? prepared.value_text(v, best.g) : prepared.text(best.value), prepared.text(best.uncertainty), prepared.text(best.safety_factor),
                                   prepared.text(best.p_m), prepared.text(best.p_U), prepared.text(best.error_estimate),
                                   prepared.text(best.noise), diagnosis});
            if (!best.kind.empty()) notes.push_back(options.vars[v] + ": " + best.kind + " estimate: " + best_kind_note(best.kind));
        }
        if (with_error) {
            std::optional<Real> error, abs_error;
            if (best.value) error = finite_or_na(Real(prepared.exacts[v][best.g] - *best.value));
            if (error) abs_error = abs(*error);
            row.insert(row.end(), {prepared.text(error), prepared.text(abs_error)});
        }
        rows.push_back(row);
    }
    if (options.summary()) {
        std::string out;
        for (const auto& line : summary) out += line + "\n";
        return out;
    }
    levels::LevelsWriter writer(provenance<Real>(options, type), columns);
    writer.name_columns({"var"});
    writer.comment(input_line(table, type, prepared));
    writer.comment(settings_line(options, prepared, epsilons));
    writer.comment("uncertainty = F_s error_estimate + noise; error_estimate = |V[g][m] - V[g-1][m]| / (r(p_m) - 1); "
                   "ok cells: F_s = F_0 max(1, (r(p_m) - 1) / (r(p_U) - 1)), F_0 = 1.25 when the coarser cell is ok too, 3 "
                   "when it has a single difference; non-asymptotic cells with p_m/2 <= p_U <= 2 p_m (within the order tolerance) and a "
                   "departure that does not grow, next to an ok column: F_s = FS(P) max(1, (r(p_m) - 1) / (r(p_U) - 1)), FS = 2.45 - 0.85 P (P <= 1), "
                   "16.4 P - 14.8 (P > 1) (Xing and Stern 2010); a candidate a finer value of its column contradicts "
                   "(further than U) is dropped; else a constant sequence gives its finest value with U from the noise, "
                   "two or three levels a two-level estimate (F_s = 3); abstain when none qualifies");
    for (const auto& line : noise_lines) writer.comment(line);
    for (const auto& note : notes) writer.comment(note);
    for (const auto& row : rows) writer.row(row);
    return writer.render(table_format(options.format));
}

}  // namespace rre::program
