// best_orders: the data of Fig. 15, case III's effective orders p_E of psi(1/2) and psi_mean per
// extrapolation m, judged by the one criterion (order_criterion.hpp) against the a priori p_m at
// every m, past the point where Table 4's set stops; beside each, the exact-arithmetic p_E at the
// same level and whether a binary128 computation with our round-off is guaranteed to obtain p_m.
//
// The paper's Fig. 15 "selected the most accurate numerical solution ... in each extrapolation"
// and plots its p_E up to 16 at m = 7. Here each m shows the level that decides the criterion:
// the hit nearest p_m, or the closest miss; a reader sees the values (12.12, 14.10, 16.35 at
// N_p = 2048 for psi(1/2)), whether they count (within the band u + d of the criterion) and whether exact arithmetic gives
// the same there (then they are the scheme's own pre-asymptotic orders, not round-off).
//
//   best_orders --rre III:mid:known=FILE --rre III:mean:known=FILE --exact-rre III:mid:known=FILE
//               --exact-rre III:mean:known=FILE --levels III=FILE --exact-levels III=FILE
//               -o paper/tables/fig15_best_orders.txt
#include <cmath>
#include <string>
#include <vector>

#include "errors.hpp"
#include "format/table_text.hpp"
#include "layout.hpp"
#include "options.hpp"
#include "order_criterion.hpp"
#include "program.hpp"
#include "three_way.hpp"

namespace {

using report::Number;

std::string sci(const std::optional<Number>& x) {
    return x ? levels::scientific_text(*x, 4) : "NA";
}

int body(const std::vector<std::string>& arguments) {
    std::string output;
    report::ThreeWayInputs inputs;
    cli::Options options("best_orders", "usage: best_orders --rre III:mid:known=FILE --rre III:mean:known=FILE "
                                        "--exact-rre ... --levels III=FILE --exact-levels III=FILE -o FILE",
                         "Fig. 15 data: case III p_E per m by the criterion, ours beside exact arithmetic.");
    inputs.declare(options);
    options.text("output,o", output, "FILE", "the data file to write").require("output");
    if (options.parse(arguments) == cli::Options::Outcome::done) return levels::exit_ok;
    inputs.check();

    const report::OrderCriterion criterion;
    std::vector<std::string> columns{"m", "p_m"};
    for (const char* var : {"mid", "mean"})
        for (const char* name : {"Np", "p_E", "p_E_exact", "band", "obtained", "resolved", "abs_error", "abs_error_exact"})
            columns.push_back(std::string(name) + "_" + var);
    report::TextTable table("best_orders " + inputs.provenance(), columns);
    table.comments({
        "Fig. 15 data: case III, known-order RRE, p_E of psi(1/2) (_mid) and psi_mean (_mean) per extrapolation m,",
        "judged against p_m = p0 + m dp (Eq. 34) at every m. Np: the level deciding the criterion at m (the hit",
        "nearest p_m, or the closest miss); p_E: ours there; p_E_exact: the exact-arithmetic p_E there; band: the",
        "criterion's u + d there (NA: it reaches dp/2, or no exact limit at m: the cell decides nothing); obtained:",
        "yes when ours is within the criterion's band u + d of p_m; resolved: yes when the exact triangle obtains p_m at some",
        "level even with our binary128 round-off bound against it; abs_error, abs_error_exact: |E| there.",
    });
    table.comments(report::criterion_text(criterion));
    struct Var {
        report::TriangleKey key;
        std::vector<report::OrderSample> ours, exact;
    };
    std::vector<Var> vars;
    int last = -1;
    for (const char* var : {"mid", "mean"}) {
        const report::TriangleKey key{"III", var, "known"};
        vars.push_back({key, report::measured_samples(inputs.ours(key), inputs.exact(key), inputs.bound(key), "p_E"),
                        report::exact_samples(inputs.exact(key), inputs.bound(key), "p_E")});
        for (const auto& s : vars.back().ours) last = std::max(last, s.m);
    }
    for (int m = 0; m <= last; ++m) {
        const Number p_m = criterion.p0 + Number(m) * criterion.dp;
        std::vector<std::string> row{std::to_string(m), report::order_text(p_m)};
        for (const Var& v : vars) {
            const report::OrderAtM ours = report::order_at(v.ours, m, p_m, criterion);
            const report::OrderAtM resolved = report::order_at(v.exact, m, p_m, criterion, report::HitRule::guaranteed);
            if (!ours.any_value) {
                row.insert(row.end(), {"NA", "NA", "NA", "NA", "no", resolved.obtained ? "yes" : "no", "NA", "NA"});
                continue;
            }
            const report::RreCell* o = inputs.ours(v.key).find(ours.decided_Np, m);
            const report::RreCell* e = inputs.exact(v.key).find(ours.decided_Np, m);
            row.push_back(std::to_string(ours.decided_Np));
            row.push_back(report::fixed_text(ours.decided_value, 4));
            row.push_back(e && e->p_E ? report::fixed_text(*e->p_E, 4) : "NA");
            const Number band = ours.decided_spread + ours.decided_drift;
            row.push_back(band < criterion.dp / 2 ? report::fixed_text(band, 4) : "NA");
            row.push_back(ours.obtained ? "yes" : "no");
            row.push_back(resolved.obtained ? "yes" : "no");
            row.push_back(sci(o ? o->abs_error : std::nullopt));
            row.push_back(sci(e ? e->abs_error : std::nullopt));
        }
        table.row(row);
    }
    report::write_output(output, table.text());
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) { return cli::run_program("best_orders", argc, argv, body); }
