// The tables study_summary writes, one function per mode: the program parses its command line
// and calls these; the tests call them on triangles written by hand. Every table is a text twin
// of the report's convention (paper/lib/layout.hpp) with `provenance` as its first line.
#pragma once

#include <string>
#include <vector>

#include "layout.hpp"
#include "paper_values.hpp"
#include "study_analysis.hpp"

namespace studies {

// A triangle with the label its columns and keys carry.
struct LabelledTriangle {
    std::string label, path;
    Triangle triangle;
};

// key value: per triangle, the onset of round-off, the smallest |E| diagnosed ok, the highest
// order obtained (the one criterion, true orders p0 + k dp), the diagnosis counts.
report::TextTable triangles_table(const std::string& provenance, const std::vector<LabelledTriangle>& triangles,
                                  Number p0, Number dp);
// Np LABEL...: per level, the smallest |E| over m (NA where a triangle has no such level).
report::TextTable floors_table(const std::string& provenance, const std::vector<LabelledTriangle>& triangles);
// m p_m LABEL...: per m, p_E of the ok cell closest to p_m = p0 + m dp (NA where none).
report::TextTable orders_table(const std::string& provenance, const std::vector<LabelledTriangle>& triangles,
                               Number p0, Number dp);
// label Np m ... (by_level) or label m Np ...: every cell of level Np = `wanted` or of column
// m = `wanted`, triangle after triangle. levels::InputError naming the file of a triangle that
// has no such cell.
report::TextTable cells_table(const std::string& provenance, const std::vector<LabelledTriangle>& triangles,
                              bool by_level, long wanted);
// key value: the temporal error of Crank-Nicolson with dt = 1/steps on case III's mode
// sin(pi x), |e^{-pi^2} - R^steps| with R = (1 - pi^2 dt/2)/(1 + pi^2 dt/2), in 420-bit MPFR.
report::TextTable cn_floor_table(const std::string& provenance, long steps);

// The paper's Table 1 cells below `below`, each beside the round-off-free |E| of the reference
// triangle and our binary128 |E|, with verdicts (roundoff_verdict with `close` and `far`).
struct Table1Settings {
    Number below = 0;
    Number close = Number(1) / 4;
    Number far = 10;
};
struct Table1Tables {
    report::TextTable cells, summary;
    std::string latex;  // the discretization cells as a LaTeX float
};
// levels::InputError naming `paper_path` for a printed value that is not a number.
Table1Tables table1_tables(const std::string& provenance, const Triangle& reference, const Triangle& ours,
                           const std::vector<report::PaperValue>& paper, const std::string& paper_path,
                           const Table1Settings& settings);

}  // namespace studies
