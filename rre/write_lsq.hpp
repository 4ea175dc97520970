// rre --lsq: the least-squares uncertainty of Eca and Hoekstra (2014) of the finest level's value,
// one row per --var (lsq.hpp).
#pragma once

#include "lsq.hpp"
#include "run_common.hpp"

namespace rre::program {

template <class Real>
std::string write_lsq(const Options& options, const levels::LevelsTable& table, const WorkingType& type) {
    using std::abs;
    const Prepared<Real> prepared = prepare<Real>(options, table);
    const bool with_error = prepared.with_exact();
    const std::size_t finest = prepared.h.size() - 1;
    std::vector<std::string> columns{"var", "Np", "h", "value", "uncertainty", "phi0", "p", "fit", "weighted",
                                     "sigma", "data_range", "F_s", "epsilon", "deviation"};
    if (with_error) columns.insert(columns.end(), {"error", "abs_error"});
    levels::LevelsWriter writer(provenance<Real>(options, type), columns);
    writer.comment(input_line(table, type));
    writer.comment("least-squares uncertainty of the finest level, Eca and Hoekstra (2014), J. Comput. Phys. 262, "
                   "104-130, " +
                   (options.p0_given ? "formal order p_th = " + options.p0 +
                                           ": fits 1, 2, 12 in h^s, h^p_th, both (s = p_th/2), thresholds on p scaled by s"
                                     : std::string("for a nominally second-order method (p_th = 2, --p0 gives another)")) +
                   "; " + spacing_text(prepared.spacing));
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
                                     levels::format_real(prepared.h[finest]),
                                     number_text(value),
                                     cell_text(r.uncertainty),
                                     cell_text(r.phi0),
                                     r.p_established ? cell_text(r.p) : std::string("NA"),
                                     computed ? lsq_fit_name(r.fit) : "NA",
                                     computed ? (r.weighted ? "yes" : "no") : "NA",
                                     cell_text(r.sigma),
                                     cell_text(r.data_range),
                                     cell_text(r.safety_factor),
                                     cell_text(r.epsilon),
                                     cell_text(r.deviation)};
        if (with_error) {
            const std::optional<Real> error = finite_or_na(Real(prepared.exacts[v][finest] - value));
            std::optional<Real> abs_error;
            if (error) abs_error = abs(*error);
            row.insert(row.end(), {cell_text(error), cell_text(abs_error)});
        }
        rows.push_back(row);
    }
    for (const auto& row : rows) writer.row(row);
    return writer.render(table_format(options.format));
}

}  // namespace rre::program
