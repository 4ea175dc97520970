// sph_bench race: our case III solver against the paper-style baseline, the floor of the
// arithmetic, and the share of RRE in the cost of every case (bench.hpp).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include "atomic_file.hpp"
#include "bench.hpp"
#include "closed_forms.hpp"
#include "errors.hpp"
#include "heat_solver.hpp"
#include "kernels.hpp"
#include "levels_file.hpp"
#include "operation_floor.hpp"
#include "paper_baseline.hpp"
#include "precision.hpp"
#include "real_text.hpp"
#include "richardson.hpp"
#include "rre_app.hpp"
#include "timing.hpp"

namespace bench {
namespace {

using Real = levels::float128;
using Wide = boost::multiprecision::cpp_bin_float_50;

struct Values {
    Real mid, mean;
};

// The `solver` program's path for one case III level (levels_run.cpp calls the same function).
Values ours(std::size_t intervals) {
    const auto solution = sph::solve_level<Real>(sph::HeatCase::III, sph::CubicSplineKernel{}, intervals);
    return {solution.psi_mid, solution.psi_mean};
}

// The baseline on the same problem: psi^0 = sin(pi x_i) at x_i = i / N_p, zero walls, dt = h,
// N_p steps; psi_mean by the same trapezoid rule.
Values baseline(std::size_t intervals) {
    const sph::HeatProblem<Real> problem{sph::HeatCase::III};
    const Real h = Real(1) / Real(intervals);
    std::vector<Real> psi(intervals + 1);
    for (std::size_t i = 0; i <= intervals; ++i) psi[i] = problem.initial_value(Real(i) / Real(intervals));
    psi.front() = problem.left_boundary();
    psi.back() = problem.right_boundary();
    paper_baseline_crank_nicolson(psi, h, h, intervals);
    return {psi[intervals / 2], sph::trapezoid_mean(psi, h)};
}

struct RaceRow {
    std::size_t intervals = 0;
    std::vector<double> ours_samples, baseline_samples;
    double ours_s = 0, baseline_s = 0;
    Values ours_values{}, baseline_values{};
    Real closed_mid = 0, closed_mean = 0;  // the discrete system's exact solution (closed_forms.hpp)
    Real ours_bound = 0, baseline_bound = 0;
    bool agree = false;
};

// Round-off bounds against the closed form of the discrete system (max |psi^0| = 1). Ours: the model
// of the solver's own tests (solver/tests/test_closed_forms.cpp), 4 sqrt(N_p) eps. The baseline forms
// B psi^n explicitly, adding terms N_p times larger than their sum at every one of N_p steps: N_p^2 eps
// (the growth the solver's tests note for arithmetic without the row excess).
Real ours_roundoff_bound(std::size_t intervals) {
    using std::sqrt;
    return Real(4) * std::numeric_limits<Real>::epsilon() * sqrt(Real(intervals));
}

Real baseline_roundoff_bound(std::size_t intervals) {
    return Real(intervals) * Real(intervals) * std::numeric_limits<Real>::epsilon();
}

std::string e3(const Real& x) { return sci(static_cast<double>(x)); }

struct CaseShare {
    int case_number = 0;
    std::vector<std::size_t> levels;      // N_p of the pipeline's levels file
    std::vector<double> solve_s;          // median solve time per level, -1 where not timed
    double solve_sum = 0;                 // sum over the timed levels
    bool all_levels_timed = true;
    Timing rre_values, rre_known, rre_core, rre_program;
};

const char* roman(int c) { return c == 1 ? "I" : c == 2 ? "II" : "III"; }

sph::HeatCase heat_case(int c) { return c == 1 ? sph::HeatCase::I : c == 2 ? sph::HeatCase::II : sph::HeatCase::III; }

// The RRE of one case's levels, four ways, from the least to the most work:
//   values:   the extrapolation proper, Eq. (33): every V[g][m] of psi_mid and psi_mean by the
//             library's rre::richardson_step, known orders p_m = 2 + 2m;
//   known:    rre::extrapolate of both variables with known orders and the exact values: the
//             values plus p_U, psi_inf, U, |E|, p_E, the noise floor and the diagnosis;
//   pipeline: the four triangles the Makefile asks rre for (psi_mid and psi_mean, known and apparent
//             orders), rre::extrapolate on the parsed columns;
//   program:  rre::run for the same four, the rre program without file I/O (text parsed, output
//             text formatted).
void time_rre(const levels::LevelsTable& table, CaseShare& share, int repeats) {
    const std::vector<Real> h = table.column<Real>("h");
    const Real q = h[0] / h[1];
    struct Var {
        std::vector<Real> values, exact;
    };
    const Var mid{table.column<Real>("psi_mid"), table.column<Real>("exact_mid")};
    const Var mean{table.column<Real>("psi_mean"), table.column<Real>("exact_mean")};
    rre::Settings<Real> known, apparent;
    known.orders = rre::Orders::known;
    apparent.orders = rre::Orders::apparent;
    share.rre_values = time_calls(
        [&] {
            for (const Var* var : {&mid, &mean}) {
                std::vector<Real> column = var->values;  // column m, overwritten in place
                const std::size_t levels_count = column.size();
                for (std::size_t m = 1; m < levels_count; ++m)
                    for (std::size_t g = levels_count - 1; g >= m; --g)  // fine to coarse: V[g-1][m-1] still there
                        column[g] = *rre::richardson_step(column[g - 1], column[g], q, Real(2 + 2 * int(m - 1)));
                keep(column);
            }
        },
        repeats, 5e-3);
    share.rre_known = time_calls(
        [&] {
            for (const Var* var : {&mid, &mean}) {
                const auto triangle = rre::extrapolate(var->values, q, known, var->exact);
                keep(triangle);
            }
        },
        repeats, 5e-3);
    share.rre_core = time_calls(
        [&] {
            for (const Var* var : {&mid, &mean})
                for (const auto* settings : {&known, &apparent}) {
                    const auto triangle = rre::extrapolate(var->values, q, *settings, var->exact);
                    keep(triangle);
                }
        },
        repeats, 5e-3);
    std::vector<rre::Options> runs;
    for (const char* var : {"mid", "mean"})
        for (const rre::Orders orders : {rre::Orders::known, rre::Orders::apparent}) {
            rre::Options o;
            o.vars = {std::string("psi_") + var};
            o.vars_given = true;
            o.exact_columns = {std::string("exact_") + var};
            o.orders = orders;
            runs.push_back(o);
        }
    share.rre_program = time_calls(
        [&] {
            for (const auto& o : runs) {
                const std::string text = rre::run(o, table);
                keep(text);
            }
        },
        repeats, 5e-3);
}

}  // namespace

int run_race(const RaceOptions& options) {
    if (options.repeats < 1) throw levels::UsageError("--repeats must be at least 1");
    if (options.case3_last_level < 3 || options.case3_last_level > 15)
        throw levels::UsageError("--case3-last-level must be in 3..15 (the pipeline's case III levels)");
    Progress progress("sph_bench race");
    const std::string load_start = load_average();

    // ---- The race, with the operation costs measured before every repeat ---------------------------
    // Alternating the two solvers and the cost measurement spreads a change of load over all three.
    std::vector<OperationCost> costs;
    std::vector<RaceRow> race;
    for (const std::size_t intervals : {std::size_t(4096), std::size_t(8192)}) {
        RaceRow row;
        row.intervals = intervals;
        for (int r = 0; r < options.repeats; ++r) {
            const std::string of = " N_p = " + std::to_string(intervals) + ", repeat " + std::to_string(r + 1) +
                                   " of " + std::to_string(options.repeats);
            progress.show("binary128 operation costs," + of);
            costs.push_back(measure_operation_cost<Real>(4096, 41));
            progress.show("ours," + of);
            double start = cpu_seconds();
            row.ours_values = ours(intervals);
            row.ours_samples.push_back(cpu_seconds() - start);
            progress.show("baseline," + of);
            start = cpu_seconds();
            row.baseline_values = baseline(intervals);
            row.baseline_samples.push_back(cpu_seconds() - start);
        }
        row.ours_s = median(row.ours_samples);
        row.baseline_s = median(row.baseline_samples);
        const auto closed = closed_form::discrete_solution<Wide>(sph::HeatCase::III, intervals);
        row.closed_mid = Real(closed.mid);
        row.closed_mean = Real(closed.mean);
        using std::abs;
        row.ours_bound = ours_roundoff_bound(intervals);
        row.baseline_bound = baseline_roundoff_bound(intervals);
        row.agree = abs(row.ours_values.mid - row.closed_mid) <= row.ours_bound &&
                    abs(row.ours_values.mean - row.closed_mean) <= row.ours_bound &&
                    abs(row.baseline_values.mid - row.closed_mid) <= row.baseline_bound &&
                    abs(row.baseline_values.mean - row.closed_mean) <= row.baseline_bound;
        race.push_back(row);
    }
    auto cost_median = [&](double OperationCost::*field) {
        std::vector<double> v;
        for (const auto& c : costs) v.push_back(c.*field);
        return median(v);
    };
    OperationCost cost;
    for (double OperationCost::*field :
         {&OperationCost::add_ns, &OperationCost::multiply_ns, &OperationCost::divide_ns,
          &OperationCost::chained_add_ns, &OperationCost::chained_multiply_ns, &OperationCost::forward_pair_ns,
          &OperationCost::back_pair_ns, &OperationCost::inline_chained_add_ns,
          &OperationCost::inline_chained_multiply_ns, &OperationCost::inline_forward_pair_ns,
          &OperationCost::inline_back_pair_ns})
        cost.*field = cost_median(field);

    // ---- RRE against the solve, every case ---------------------------------------------------------
    std::vector<CaseShare> shares;
    for (int c = 1; c <= 3; ++c) {
        CaseShare share;
        share.case_number = c;
        const std::string file = options.data + "/solver/case" + std::to_string(c) + "_cubic.txt";
        if (!std::ifstream(file))
            throw levels::InputError(file, 0,
                                     "missing: the race times the RRE on the pipeline's levels files (run `make data`)");
        const levels::LevelsTable table = levels::read_levels_file(file);
        for (const auto& cell : table.rows) share.levels.push_back(std::stoul(cell[table.column_index("Np")]));
        for (const std::size_t intervals : share.levels) {
            double seconds = -1;
            const RaceRow* raced = nullptr;
            for (const auto& row : race)
                if (c == 3 && row.intervals == intervals) raced = &row;
            if (raced) {
                seconds = raced->ours_s;  // the same call, already timed
            } else if (c != 3 || intervals <= (std::size_t(1) << options.case3_last_level)) {
                progress.show(std::string("solve time, case ") + roman(c) + ", N_p = " + std::to_string(intervals));
                const int repeats = c == 3 && intervals >= 2048 ? options.repeats : 5;
                seconds = time_calls(
                              [&] {
                                  const auto s = sph::solve_level<Real>(heat_case(c), sph::CubicSplineKernel{}, intervals);
                                  keep(s.psi_mid);
                              },
                              repeats)
                              .median_seconds;
            }
            share.solve_s.push_back(seconds);
            if (seconds >= 0)
                share.solve_sum += seconds;
            else
                share.all_levels_timed = false;
        }
        progress.show(std::string("RRE time, case ") + roman(c));
        time_rre(table, share, 11);
        shares.push_back(share);
    }
    progress.clear();
    const std::string load_end = load_average();

    // ---- The floors ---------------------------------------------------------------------------------
    // Per half-domain row and step the fast path does 5 operations: forward sweep add + multiply,
    // back substitution multiply + add, update subtract (crank_nicolson.hpp, folded_step); a step
    // has N_p / 2 rows, and N_p - 1 interior particles move, hence (N_p/2)/(N_p-1) rows per
    // particle-step.
    // The solver's sweeps use the inline binary128 operations (solver/binary128_arithmetic.hpp), so
    // beside the floors of the library operations stand the same floors with the inline ones.
    struct Floors {
        double chained, throughput, recurrences;
        double inline_chained, inline_recurrences;
    };
    auto floors_of = [&](std::size_t intervals) {
        const double n = static_cast<double>(intervals);
        const double rows = (n / 2) / (n - 1);
        return Floors{rows * (3 * cost.chained_add_ns + 2 * cost.chained_multiply_ns),
                      rows * (3 * cost.add_ns + 2 * cost.multiply_ns),
                      rows * (cost.forward_pair_ns + cost.back_pair_ns),
                      rows * (3 * cost.inline_chained_add_ns + 2 * cost.inline_chained_multiply_ns),
                      rows * (cost.inline_forward_pair_ns + cost.inline_back_pair_ns)};
    };

    // ---- The table ---------------------------------------------------------------------------------
    using std::abs;
    const Real eps = std::numeric_limits<Real>::epsilon();
    std::ostringstream out;
    out << "# sph_bench race: case III Crank-Nicolson, binary128, ours against the paper-style baseline\n"
        << "# Machine-dependent (timings): not a deterministic artifact, never committed.\n"
        << "# CPU: " << cpu_model() << "; " << online_cpus() << " online CPUs\n"
        << "# load average (1, 5, 15 min): " << load_start << " at start, " << load_end << " at end\n"
        << "# times: process CPU time (CLOCK_PROCESS_CPUTIME_ID), medians of repeats\n"
        << "#\n"
        << "# 1. binary128 operation costs, ns: medians over " << costs.size()
        << " measurements (one before every race run), each the median of 41 passes over 4096 operands\n"
        << "#    independent (throughput): add " << fixed(cost.add_ns, 2) << ", multiply " << fixed(cost.multiply_ns, 2)
        << ", divide " << fixed(cost.divide_ns, 2) << "\n"
        << "#    chained (latency):        add " << fixed(cost.chained_add_ns, 2) << ", multiply "
        << fixed(cost.chained_multiply_ns, 2) << "\n"
        << "#    the solver's recurrences: forward y = (a + y) b " << fixed(cost.forward_pair_ns, 2)
        << " per add+multiply, back v = a + b v " << fixed(cost.back_pair_ns, 2) << " per multiply+add\n"
        << "#    inline operations (solver/binary128_arithmetic.hpp, bit-identical; what the solver's sweeps use),\n"
        << "#      chained: add " << fixed(cost.inline_chained_add_ns, 2) << ", multiply "
        << fixed(cost.inline_chained_multiply_ns, 2) << "; recurrences: forward " << fixed(cost.inline_forward_pair_ns, 2)
        << ", back " << fixed(cost.inline_back_pair_ns, 2) << "\n"
        << "#\n"
        << "# 2. the race (" << options.repeats << " alternating repeats each; ours = sph::solve_level, the solver's path:\n"
        << "#    mirrored half domain, 5 operations per half-domain row and step: 3 add/sub, 2 mul;\n"
        << "#    baseline = bench/paper_baseline.hpp: full domain, B psi formed, Thomas redone every step:\n"
        << "#    6 mul, 5 add/sub, 2 div per unknown and step). ns per particle-step = time / (N_p (N_p - 1)).\n"
        << "# columns: Np  ours_s  baseline_s  ratio  ours_ns  baseline_ns  floor_ns  ours_over_floor  "
           "floor_throughput_ns  ours_over_floor_throughput  recurrences_ns  ours_over_recurrences  agree\n";
    for (const auto& row : race) {
        const double n = static_cast<double>(row.intervals);
        const double particle_steps = n * (n - 1);  // N_p steps of N_p - 1 interior particles
        const Floors f = floors_of(row.intervals);
        const double ours_ns = 1e9 * row.ours_s / particle_steps;
        const double base_ns = 1e9 * row.baseline_s / particle_steps;
        out << row.intervals << "  " << sci(row.ours_s, 4) << "  " << sci(row.baseline_s, 4) << "  "
            << fixed(row.ours_s / row.baseline_s, 3) << "  " << fixed(ours_ns, 2) << "  " << fixed(base_ns, 2) << "  "
            << fixed(f.chained, 2) << "  " << fixed(ours_ns / f.chained, 3) << "  " << fixed(f.throughput, 2) << "  "
            << fixed(ours_ns / f.throughput, 3) << "  " << fixed(f.recurrences, 2) << "  "
            << fixed(ours_ns / f.recurrences, 3) << "  " << (row.agree ? "yes" : "NO") << "\n";
    }
    out << "#    floor_ns (the one the target is judged on) = (N_p/2)/(N_p-1) x (3 chained add + 2 chained multiply):\n"
        << "#    the sweeps are two first-order recurrences, so 4 of the 5 operations wait for the previous result and\n"
        << "#    cost their latency, not their throughput. floor_throughput_ns = the same count at throughput: a bound\n"
        << "#    only code that overlaps independent chains could approach. recurrences_ns = the two recurrences\n"
        << "#    measured as such (forward + back pair, the update hidden in their shadow): the nearest proxy.\n"
        << "#    These floors are of the library operations (libgcc soft-fp); the solver's sweeps use the inline ones.\n"
        << "#    The same floors with the inline operations (floor_inline_ns: 3 chained add + 2 chained multiply;\n"
        << "#    recurrences_inline_ns: forward + back pair):\n";
    for (const auto& row : race) {
        const double n = static_cast<double>(row.intervals);
        const Floors f = floors_of(row.intervals);
        const double ours_ns = 1e9 * row.ours_s / (n * (n - 1));
        out << "#    N_p = " << row.intervals << ": floor_inline_ns " << fixed(f.inline_chained, 2) << ", ours_over_floor_inline "
            << fixed(ours_ns / f.inline_chained, 3) << "; recurrences_inline_ns " << fixed(f.inline_recurrences, 2)
            << ", ours_over_recurrences_inline " << fixed(ours_ns / f.inline_recurrences, 3) << "\n";
    }
    for (const auto& row : race) {
        out << "#    N_p = " << row.intervals << ": psi(1/2) ours " << levels::format_real(row.ours_values.mid)
            << ", baseline " << levels::format_real(row.baseline_values.mid) << ", closed form of the discrete system "
            << levels::format_real(row.closed_mid) << "\n"
            << "#      |ours - closed form| " << e3(abs(row.ours_values.mid - row.closed_mid)) << " (psi_mean "
            << e3(abs(row.ours_values.mean - row.closed_mean)) << "), bound 4 sqrt(N_p) eps = " << e3(row.ours_bound)
            << "; |baseline - closed form| " << e3(abs(row.baseline_values.mid - row.closed_mid)) << " (psi_mean "
            << e3(abs(row.baseline_values.mean - row.closed_mean)) << ") = "
            << fixed(static_cast<double>(abs(row.baseline_values.mid - row.closed_mid) / eps), 0)
            << " eps, bound N_p^2 eps = " << e3(row.baseline_bound) << "; |ours - baseline| "
            << e3(abs(row.ours_values.mid - row.baseline_values.mid)) << "\n";
        out << "#      samples [s]: ours";
        for (double v : row.ours_samples) out << " " << sci(v, 4);
        out << "; baseline";
        for (double v : row.baseline_samples) out << " " << sci(v, 4);
        out << "\n";
    }
    out << "#    agree: both within their round-off bounds of the closed form (solver/tests/closed_forms.hpp). The\n"
        << "#    baseline forms B psi = (1 - 2s) psi_i + s (psi_{i-1} + psi_{i+1}), s = N_p / 2: terms N_p times larger\n"
        << "#    than their sum, so its rounding grows about like N_p^2 eps; ours solves A (psi^{n+1} + psi^n) = 2 psi^n\n"
        << "#    with the pivots from the row excess and stays within the solver tests' 4 sqrt(N_p) eps.\n"
        << "#\n"
        << "# 3. RRE against the solve, every case (levels of DATA/solver/caseN_cubic.txt, binary128)\n"
        << "#    solve_sum_s: sum over the levels of the median sph::solve_level time. RRE, medians of 11 samples:\n"
        << "#    values = Eq. (33) alone, every V[g][m] of psi_mid and psi_mean (rre::richardson_step);\n"
        << "#    known = rre::extrapolate of both, known orders, with p_U, |E|, p_E, noise floor and diagnosis;\n"
        << "#    pipeline = the four triangles the Makefile asks for (both variables, known and apparent orders);\n"
        << "#    program = rre::run for those four: the rre program without file I/O (text parsed and written).\n"
        << "# columns: case  levels  solve_sum_s  complete  values_s  values_pct  known_s  known_pct  pipeline_s  "
           "pipeline_pct  program_s  program_pct\n";
    for (const auto& share : shares) {
        auto pct = [&](const Timing& t) { return sci(100 * t.median_seconds / share.solve_sum, 3); };
        out << roman(share.case_number) << "  " << share.levels.size() << "  " << sci(share.solve_sum, 4) << "  "
            << (share.all_levels_timed ? "yes" : "no") << "  " << sci(share.rre_values.median_seconds, 4) << "  "
            << pct(share.rre_values) << "  " << sci(share.rre_known.median_seconds, 4) << "  " << pct(share.rre_known)
            << "  " << sci(share.rre_core.median_seconds, 4) << "  " << pct(share.rre_core) << "  "
            << sci(share.rre_program.median_seconds, 4) << "  " << pct(share.rre_program) << "\n";
    }
    out << "#    complete = no: case III levels above N_p = 2^" << options.case3_last_level
        << " were not re-timed (about half a minute more);\n"
        << "#    the sum is then a lower bound and the percentages are upper bounds.\n"
        << "#    per-level solve medians [s]:\n";
    for (const auto& share : shares) {
        out << "#    " << roman(share.case_number) << ":";
        for (std::size_t k = 0; k < share.levels.size(); ++k)
            out << " " << share.levels[k] << "=" << (share.solve_s[k] >= 0 ? sci(share.solve_s[k], 3) : std::string("NA"));
        out << "\n";
    }
    out << "#\n# targets (issue 5): ratio <= 0.25, ours_over_floor <= 1.2, RRE percent <= 1\n";
    levels::write_file_atomically(options.output, out.str());

    if (!options.summary.empty()) {
        levels::LevelsWriter summary("sph_bench race: summary for the report; machine-dependent", {"key", "value"});
        summary.comment("CPU: " + cpu_model() + "; " + std::to_string(online_cpus()) + " online CPUs");
        summary.comment("load average (1, 5, 15 min): " + load_start + " at start, " + load_end + " at end");
        summary.row({"repeats", std::to_string(options.repeats)});
        for (const auto& row : race) {
            const std::string n = std::to_string(row.intervals);
            const double np = static_cast<double>(row.intervals);
            const Floors f = floors_of(row.intervals);
            const double ours_ns = 1e9 * row.ours_s / (np * (np - 1));
            summary.row({"ratio_" + n, fixed(row.ours_s / row.baseline_s, 3)});
            summary.row({"ours_s_" + n, sci(row.ours_s, 3)});
            summary.row({"baseline_s_" + n, sci(row.baseline_s, 3)});
            summary.row({"ns_per_particle_step_" + n, fixed(ours_ns, 1)});
            summary.row({"floor_ns_" + n, fixed(f.chained, 1)});
            summary.row({"over_floor_" + n, fixed(ours_ns / f.chained, 2)});
            summary.row({"floor_throughput_ns_" + n, fixed(f.throughput, 1)});
            summary.row({"over_floor_throughput_" + n, fixed(ours_ns / f.throughput, 2)});
            summary.row({"over_recurrences_" + n, fixed(ours_ns / f.recurrences, 2)});
            summary.row({"floor_inline_ns_" + n, fixed(f.inline_chained, 1)});
            summary.row({"over_floor_inline_" + n, fixed(ours_ns / f.inline_chained, 2)});
            summary.row({"over_recurrences_inline_" + n, fixed(ours_ns / f.inline_recurrences, 2)});
            summary.row({"baseline_eps_" + n,
                         fixed(static_cast<double>(abs(row.baseline_values.mid - row.closed_mid) / eps), 0)});
            summary.row({"agree_" + n, row.agree ? "yes" : "no"});
        }
        summary.row({"add_ns", fixed(cost.add_ns, 1)});
        summary.row({"multiply_ns", fixed(cost.multiply_ns, 1)});
        summary.row({"chained_add_ns", fixed(cost.chained_add_ns, 1)});
        summary.row({"chained_multiply_ns", fixed(cost.chained_multiply_ns, 1)});
        summary.row({"inline_chained_add_ns", fixed(cost.inline_chained_add_ns, 1)});
        summary.row({"inline_chained_multiply_ns", fixed(cost.inline_chained_multiply_ns, 1)});
        for (const auto& share : shares) {
            const std::string c = roman(share.case_number);
            auto pct = [&](const Timing& t) { return fixed(100 * t.median_seconds / share.solve_sum, 3); };
            summary.row({"rre_values_percent_" + c, pct(share.rre_values)});
            summary.row({"rre_known_percent_" + c, pct(share.rre_known)});
            summary.row({"rre_pipeline_percent_" + c, pct(share.rre_core)});
            summary.row({"rre_program_percent_" + c, pct(share.rre_program)});
            summary.row({"solve_sum_complete_" + c, share.all_levels_timed ? "yes" : "no"});
            summary.row({"solve_sum_s_" + c, sci(share.solve_sum, 3)});
        }
        levels::write_file_atomically(options.summary, summary.text());
    }

    // The race is honest only if both solve the same discrete problem, to round-off.
    for (const auto& row : race)
        if (!row.agree)
            throw std::runtime_error("race at N_p = " + std::to_string(row.intervals) +
                                     ": a solver is off the closed form beyond its round-off bound (see " +
                                     options.output + ")");
    return 0;
}

}  // namespace bench
