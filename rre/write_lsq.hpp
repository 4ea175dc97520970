// rre --lsq: the least-squares uncertainty of Eca and Hoekstra (2014) of the finest level's value,
// one row per --var (lsq.hpp).
#pragma once

#include "lsq.hpp"
#include "run_common.hpp"
#include "write_summary.hpp"

namespace rre::program {

template <class Real>
std::string write_lsq(const Options& options, const levels::LevelsTable& table, const WorkingType& type) {
    using std::abs;
    const Prepared<Real> prepared = prepare<Real>(options, table);
    const bool with_error = prepared.with_exact();
    const std::size_t finest = prepared.h.size() - 1;
    std::vector<std::string> columns{"var", prepared.level_label, "h", "value", "uncertainty", "phi0", "p", "fit", "weighted",
                                     "sigma", "data_range", "F_s", "epsilon", "deviation"};
    if (with_error) columns.insert(columns.end(), {"error", "abs_error"});
    levels::LevelsWriter writer(provenance<Real>(options, type), columns);
    writer.name_columns({"var"});
    std::vector<std::string> summary;
    writer.comment(input_line(table, type, prepared));
    writer.comment("least-squares uncertainty of the finest level, Eca and Hoekstra (2014), J. Comput. Phys. 262, "
                   "104-130, " +
                   (options.p0_given ? "formal order p_th = " + options.p0 +
                                           ": fits 1, 2, 12 in h^s, h^p_th, both (s = p_th/2), thresholds on p scaled by s"
                                     : std::string("for a nominally second-order method (p_th = 2, --p0 gives another)")) +
                   "; " + spacing_text(prepared.spacing, prepared.digits));
    writer.comment("uncertainty = F_s epsilon + sigma + deviation if sigma < data_range, else "
                   "3 (sigma / data_range) (epsilon + sigma + deviation)");
    std::vector<std::vector<std::string>> rows;
    for (std::size_t v = 0; v < prepared.vars.size(); ++v) {
        const LsqReport<Real> r =
            eca_hoekstra(prepared.h, prepared.vars[v],
                         options.p0_given ? std::optional<Real>(option_value<Real>("p0", options.p0)) : std::nullopt);
        const Real value = prepared.vars[v][finest];
        const bool computed = r.note.empty();
        writer.comment(options.vars[v] + ": " + (computed ? r.branch : r.note) +
                       (r.p ? "; RE fit p = " + short_text(*r.p) + (r.p_established ? "" : " (not established)")
                            : std::string()));
        std::vector<std::string> row{options.vars[v],
                                     prepared.np[finest],
                                     prepared.spacing_text_of(finest),
                                     prepared.value_text(v, finest),
                                     prepared.text(r.uncertainty),
                                     prepared.text(r.phi0),
                                     r.p_established ? prepared.text(r.p) : std::string("NA"),
                                     computed ? lsq_fit_name(r.fit) : "NA",
                                     computed ? (r.weighted ? "yes" : "no") : "NA",
                                     prepared.text(r.sigma),
                                     prepared.text(r.data_range),
                                     prepared.text(r.safety_factor),
                                     prepared.text(r.epsilon),
                                     prepared.text(r.deviation)};
        summary.push_back(
            options.vars[v] + " = " +
            (r.uncertainty ? value_with_uncertainty(value, *r.uncertainty, prepared.digits) +
                                 " (least squares, " + prepared.level_label + " = " + prepared.np[finest] +
                                 ", p = " + (r.p_established ? short_number(r.p) : std::string("NA")) + ", " +
                                 lsq_fit_name(r.fit) + ")"
                           : prepared.value_text(v, finest) + " ± NA (" + r.note + ")"));
        if (with_error) {
            const std::optional<Real> error = finite_or_na(Real(prepared.exacts[v][finest] - value));
            std::optional<Real> abs_error;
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
    for (const auto& row : rows) writer.row(row);
    return writer.render(table_format(options.format));
}

}  // namespace rre::program
