// rre's default output: the diagnosed triangle of every --var (docs/levels-format.md).
#pragma once

#include "run_common.hpp"

namespace rre::program {

template <class Real>
std::string write_triangle(const Options& options, const levels::LevelsTable& table, const WorkingType& type) {
    const Prepared<Real> prepared = prepare<Real>(options, table);
    const bool with_error = prepared.with_exact();
    const bool several = options.vars.size() > 1;
    std::vector<Triangle<Real>> triangles;
    std::string epsilons;
    for (std::size_t v = 0; v < prepared.vars.size(); ++v) {
        triangles.push_back(triangle_of(prepared, v, true));
        epsilons += (v ? ", " : "") + prepared.text(prepared.settings_for(v).input_epsilon);
    }

    std::vector<std::string> columns;
    if (several) columns.push_back("var");  // one variable keeps the layout of the pipeline's files
    columns.insert(columns.end(), {prepared.level_label, "h", "m", "value", "p_U", "psi_inf", "U"});
    if (with_error) columns.insert(columns.end(), {"error", "abs_error", "p_E"});
    columns.push_back("diagnosis");
    levels::LevelsWriter writer(provenance<Real>(options, type), columns);
    writer.name_columns({"var"});
    writer.comment(input_line(table, type, prepared));
    writer.comment(settings_line(options, prepared, epsilons));
    for (std::size_t v = 0; v < triangles.size(); ++v) writer.comment(noise_line(options.vars[v], triangles[v]));
    for (std::size_t v = 0; v < triangles.size(); ++v) {
        const Triangle<Real>& triangle = triangles[v];
        for (std::size_t g = 0; g < triangle.cells.size(); ++g) {
            for (std::size_t m = 0; m < triangle.cells[g].size(); ++m) {
                const Cell<Real>& cell = triangle.cells[g][m];
                std::vector<std::string> row;
                if (several) row.push_back(options.vars[v]);
                // m = 0 is the input value: its own text, no digit added by the working type.
                row.insert(row.end(), {prepared.np[g], prepared.spacing_text_of(g), std::to_string(m),
                                       m == 0 ? prepared.value_text(v, g) : prepared.text(cell.value), prepared.text(cell.p_U), prepared.text(cell.psi_inf),
                                       prepared.text(cell.U)});
                if (with_error)
                    row.insert(row.end(), {prepared.text(cell.error), prepared.text(cell.abs_error), prepared.text(cell.p_E)});
                row.push_back(diagnosis_name(cell.diagnosis));
                writer.row(row);
            }
        }
    }
    return writer.render(table_format(options.format));
}

}  // namespace rre::program
