// sph_bench race: our case III solver against the paper-style baseline, the floor of the
// arithmetic, and the share of RRE in the cost of every case (bench.hpp, race_parts.hpp).
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "errors.hpp"
#include "heat_solver.hpp"
#include "kernels.hpp"
#include "levels_file.hpp"
#include "paper_baseline.hpp"
#include "race_parts.hpp"
#include "real_text.hpp"

namespace bench {

namespace {

using Real = RaceReal;

// The `solver` program's path for one case III level (levels_run calls the same function).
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

// Ours is within 4 sqrt(N_p) eps of the discrete system's exact solution (the solver's tests
// check it against the closed form); the baseline forms B psi^n explicitly, adding terms N_p times
// larger than their sum at every one of its N_p steps: N_p^2 eps (max |psi^0| = 1). They solve the
// same system when they agree within the sum of the two.
Real agreement_bound(std::size_t intervals) {
    using std::sqrt;
    const Real n(intervals);
    return (Real(4) * sqrt(n) + n * n) * std::numeric_limits<Real>::epsilon();
}

std::string e3(const Real& x) { return sci(static_cast<double>(x)); }

std::string race_table(const RaceOptions& options, const std::vector<RaceRow>& race, const OperationCost& cost,
                       std::size_t cost_measurements, const std::vector<CaseShare>& shares,
                       const std::string& load_start, const std::string& load_end) {
    using std::abs;
    const Real eps = std::numeric_limits<Real>::epsilon();
    std::ostringstream out;
    out << "# sph_bench race: case III Crank-Nicolson, binary128, ours against the paper-style baseline\n"
        << "# Machine-dependent (timings): not a deterministic artifact, never committed.\n"
        << "# " << machine_text() << "\n"
        << "# load average (1, 5, 15 min): " << load_start << " at start, " << load_end << " at end\n"
        << "# times: process CPU time (CLOCK_PROCESS_CPUTIME_ID), medians of repeats\n"
        << "#\n"
        << "# 1. binary128 operation costs, ns: medians over " << cost_measurements
        << " measurements (one before every race run), each the median of 41 passes over 4096 operands\n"
        << "#    independent (throughput): add " << fixed(cost.add_ns, 2) << ", multiply " << fixed(cost.multiply_ns, 2)
        << ", divide " << fixed(cost.divide_ns, 2) << "\n"
        << "#    chained (latency):        add " << fixed(cost.chained_add_ns, 2) << ", multiply "
        << fixed(cost.chained_multiply_ns, 2) << "\n"
        << "#    the solver's recurrences: forward y = (a + y) b " << fixed(cost.forward_pair_ns, 2)
        << " per add+multiply, back v = a + b v " << fixed(cost.back_pair_ns, 2) << " per multiply+add\n"
        << "#    inline operations (binary128/binary128_arithmetic.hpp, bit-identical; what the solver's sweeps use),\n"
        << "#      chained: add " << fixed(cost.inline_chained_add_ns, 2) << ", multiply "
        << fixed(cost.inline_chained_multiply_ns, 2) << "; recurrences: forward " << fixed(cost.inline_forward_pair_ns, 2)
        << ", back " << fixed(cost.inline_back_pair_ns, 2) << "\n"
        << "#\n"
        << "# 2. the race (" << options.repeats << " alternating repeats each; ours = sph::solve_level, the solver's path:\n"
        << "#    mirrored half domain, 5 operations per half-domain row and step: 3 add/sub, 2 mul;\n"
        << "#    baseline = bench/paper_baseline.hpp: full domain, B psi formed, Thomas redone every step:\n"
        << "#    6 mul, 5 add/sub, 2 div per unknown and step). ns per particle-step = time / (N_p (N_p - 1)).\n"
        << "Np ours_s baseline_s ratio ours_ns baseline_ns floor_ns ours_over_floor floor_throughput_ns "
           "ours_over_floor_throughput recurrences_ns ours_over_recurrences agree\n";
    for (const auto& row : race) {
        const double n = static_cast<double>(row.intervals);
        const double particle_steps = n * (n - 1);  // N_p steps of N_p - 1 interior particles
        const Floors f = floors_of(cost, row.intervals);
        const double ours_ns = 1e9 * row.ours_s / particle_steps;
        const double base_ns = 1e9 * row.baseline_s / particle_steps;
        out << row.intervals << " " << sci(row.ours_s, 4) << " " << sci(row.baseline_s, 4) << " "
            << fixed(row.ours_s / row.baseline_s, 3) << " " << fixed(ours_ns, 2) << " " << fixed(base_ns, 2) << " "
            << fixed(f.chained, 2) << " " << fixed(ours_ns / f.chained, 3) << " " << fixed(f.throughput, 2) << " "
            << fixed(ours_ns / f.throughput, 3) << " " << fixed(f.recurrences, 2) << " "
            << fixed(ours_ns / f.recurrences, 3) << " " << (row.agree ? "yes" : "no") << "\n";
    }
    out << "#    floor_ns = (N_p/2)/(N_p-1) x (3 chained add + 2 chained multiply): the sweeps are two first-order\n"
        << "#    recurrences, so 4 of the 5 operations wait for the previous result and cost their latency.\n"
        << "#    floor_throughput_ns: the same count at throughput; recurrences_ns: the two recurrences measured as\n"
        << "#    such. These floors are of the library operations; with the inline ones the solver uses:\n";
    for (const auto& row : race) {
        const double n = static_cast<double>(row.intervals);
        const Floors f = floors_of(cost, row.intervals);
        const double ours_ns = 1e9 * row.ours_s / (n * (n - 1));
        out << "#    N_p = " << row.intervals << ": floor_inline_ns " << fixed(f.inline_chained, 2)
            << ", ours_over_floor_inline " << fixed(ours_ns / f.inline_chained, 3) << "; recurrences_inline_ns "
            << fixed(f.inline_recurrences, 2) << ", ours_over_recurrences_inline "
            << fixed(ours_ns / f.inline_recurrences, 3) << "\n";
    }
    for (const auto& row : race) {
        out << "#    N_p = " << row.intervals << ": psi(1/2) ours " << levels::format_real(row.ours_values.mid)
            << ", baseline " << levels::format_real(row.baseline_values.mid) << "; |ours - baseline| "
            << e3(abs(row.ours_values.mid - row.baseline_values.mid)) << " = "
            << fixed(static_cast<double>(abs(row.ours_values.mid - row.baseline_values.mid) / eps), 0)
            << " eps (psi_mean " << e3(abs(row.ours_values.mean - row.baseline_values.mean))
            << "), agreement bound (4 sqrt(N_p) + N_p^2) eps = " << e3(row.bound) << "\n";
        out << "#      samples [s]: ours";
        for (double v : row.ours_samples) out << " " << sci(v, 4);
        out << "; baseline";
        for (double v : row.baseline_samples) out << " " << sci(v, 4);
        out << "\n";
    }
    out << "#    agree: ours and the baseline within the agreement bound, i.e. the same discrete system solved.\n"
        << "#\n"
        << "# 3. RRE against the solve, every case (levels of DATA/solver/caseN_cubic.txt, binary128)\n"
        << "#    solve_sum_s: sum over the levels of the median sph::solve_level time. RRE, medians of 11 samples:\n"
        << "#    values = Eq. (33) alone, every V[g][m] of psi_mid and psi_mean (rre::richardson_step);\n"
        << "#    known = rre::extrapolate of both, known orders, with p_U, |E|, p_E, noise floor and diagnosis;\n"
        << "#    pipeline = the four triangles the Makefile asks for (both variables, known and apparent orders);\n"
        << "#    program = rre::run for those four: the rre program without file I/O (text parsed and written).\n"
        << "case levels solve_sum_s complete values_s values_pct known_s known_pct pipeline_s pipeline_pct "
           "program_s program_pct\n";
    for (const auto& share : shares) {
        auto pct = [&](const Timing& t) { return sci(100 * t.median_seconds / share.solve_sum, 3); };
        out << sph::heat_case_name(share.case_number) << " " << share.levels.size() << " " << sci(share.solve_sum, 4) << " "
            << (share.all_levels_timed ? "yes" : "no") << " " << sci(share.rre_values.median_seconds, 4) << " "
            << pct(share.rre_values) << " " << sci(share.rre_known.median_seconds, 4) << " " << pct(share.rre_known)
            << " " << sci(share.rre_core.median_seconds, 4) << " " << pct(share.rre_core) << " "
            << sci(share.rre_program.median_seconds, 4) << " " << pct(share.rre_program) << "\n";
    }
    out << "#    complete = no: case III levels above N_p = 2^" << options.case3_last_level
        << " were not re-timed; the sum is then a lower bound and the percentages are upper bounds.\n"
        << "#    per-level solve medians [s]:\n";
    for (const auto& share : shares) {
        out << "#    " << sph::heat_case_name(share.case_number) << ":";
        for (std::size_t k = 0; k < share.levels.size(); ++k)
            out << " " << share.levels[k] << "=" << (share.solve_s[k] >= 0 ? sci(share.solve_s[k], 3) : std::string("NA"));
        out << "\n";
    }
    out << "#\n# targets: ratio <= 0.25, ours_over_floor <= 1.2, RRE percent <= 1\n";
    return out.str();
}

std::string summary_table(const RaceOptions& options, const std::vector<RaceRow>& race, const OperationCost& cost,
                          const std::vector<CaseShare>& shares, const std::string& load_start,
                          const std::string& load_end) {
    using std::abs;
    const Real eps = std::numeric_limits<Real>::epsilon();
    levels::LevelsWriter summary("sph_bench race: headline numbers; machine-dependent", {"key", "value"});
    summary.comment(machine_text());
    summary.comment("load average (1, 5, 15 min): " + load_start + " at start, " + load_end + " at end");
    summary.row({"repeats", std::to_string(options.repeats)});
    for (const auto& row : race) {
        const std::string n = std::to_string(row.intervals);
        const double np = static_cast<double>(row.intervals);
        const Floors f = floors_of(cost, row.intervals);
        const double ours_ns = 1e9 * row.ours_s / (np * (np - 1));
        summary.row({"ratio_" + n, fixed(row.ours_s / row.baseline_s, 3)});
        summary.row({"ours_s_" + n, sci(row.ours_s, 3)});
        summary.row({"baseline_s_" + n, sci(row.baseline_s, 3)});
        summary.row({"ns_per_particle_step_" + n, fixed(ours_ns, 1)});
        summary.row({"floor_ns_" + n, fixed(f.chained, 1)});
        summary.row({"over_floor_" + n, fixed(ours_ns / f.chained, 2)});
        summary.row({"over_floor_inline_" + n, fixed(ours_ns / f.inline_chained, 2)});
        summary.row({"ours_minus_baseline_eps_" + n,
                     fixed(static_cast<double>(abs(row.ours_values.mid - row.baseline_values.mid) / eps), 0)});
        summary.row({"agree_" + n, row.agree ? "yes" : "no"});
    }
    for (const auto& share : shares) {
        const std::string c = sph::heat_case_name(share.case_number);
        auto pct = [&](const Timing& t) { return fixed(100 * t.median_seconds / share.solve_sum, 3); };
        summary.row({"rre_values_percent_" + c, pct(share.rre_values)});
        summary.row({"rre_program_percent_" + c, pct(share.rre_program)});
        summary.row({"solve_sum_complete_" + c, share.all_levels_timed ? "yes" : "no"});
    }
    return summary.text();
}

}  // namespace


RaceRow race_level(std::size_t intervals, int repeats, std::vector<OperationCost>& costs, Progress& progress) {
    RaceRow row;
    row.intervals = intervals;
    // Alternating the two solvers and the cost measurement spreads a change of load over all three.
    for (int r = 0; r < repeats; ++r) {
        const std::string of =
            " N_p = " + std::to_string(intervals) + ", repeat " + std::to_string(r + 1) + " of " + std::to_string(repeats);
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
    using std::abs;
    row.bound = agreement_bound(intervals);
    row.agree = abs(row.ours_values.mid - row.baseline_values.mid) <= row.bound &&
                abs(row.ours_values.mean - row.baseline_values.mean) <= row.bound;
    return row;
}

OperationCost median_cost(const std::vector<OperationCost>& costs) {
    OperationCost cost;
    for (double OperationCost::*field :
         {&OperationCost::add_ns, &OperationCost::multiply_ns, &OperationCost::divide_ns,
          &OperationCost::chained_add_ns, &OperationCost::chained_multiply_ns, &OperationCost::forward_pair_ns,
          &OperationCost::back_pair_ns, &OperationCost::inline_chained_add_ns,
          &OperationCost::inline_chained_multiply_ns, &OperationCost::inline_forward_pair_ns,
          &OperationCost::inline_back_pair_ns}) {
        std::vector<double> v;
        for (const auto& c : costs) v.push_back(c.*field);
        cost.*field = median(v);
    }
    return cost;
}

// Per half-domain row and step the fast path does 5 operations: forward sweep add + multiply, back
// substitution multiply + add, update subtract (crank_nicolson.hpp, folded_step); a step has N_p / 2
// rows, and N_p - 1 interior particles move, hence (N_p/2)/(N_p-1) rows per particle-step.
Floors floors_of(const OperationCost& cost, std::size_t intervals) {
    const double n = static_cast<double>(intervals);
    const double rows = (n / 2) / (n - 1);
    return Floors{rows * (3 * cost.chained_add_ns + 2 * cost.chained_multiply_ns),
                  rows * (3 * cost.add_ns + 2 * cost.multiply_ns),
                  rows * (cost.forward_pair_ns + cost.back_pair_ns),
                  rows * (3 * cost.inline_chained_add_ns + 2 * cost.inline_chained_multiply_ns),
                  rows * (cost.inline_forward_pair_ns + cost.inline_back_pair_ns)};
}

int run_race(const RaceOptions& options) {
    if (options.repeats < 1) throw levels::UsageError("--repeats must be at least 1");
    if (options.case3_last_level < 3 || options.case3_last_level > 15)
        throw levels::UsageError("--case3-last-level must be in 3..15 (the pipeline's case III levels)");
    // Both outputs checked and opened before the race, committed together after it: a bad
    // --summary path costs no race, and no run leaves the table without its summary.
    std::vector<std::string> paths{options.output}, names{"-o"};
    if (!options.summary.empty()) {
        paths.push_back(options.summary);
        names.push_back("--summary");
    }
    auto outputs = levels::open_outputs(paths, names);
    Progress progress("sph_bench race");
    const std::string load_start = load_average();
    std::vector<OperationCost> costs;
    std::vector<RaceRow> race;
    for (const std::size_t intervals : {std::size_t(4096), std::size_t(8192)})
        race.push_back(race_level(intervals, options.repeats, costs, progress));
    const OperationCost cost = median_cost(costs);
    const std::vector<CaseShare> shares = measure_rre_shares(options, race, progress);
    progress.clear();
    const std::string load_end = load_average();
    outputs[0]->write(race_table(options, race, cost, costs.size(), shares, load_start, load_end));
    if (outputs.size() > 1) outputs[1]->write(summary_table(options, race, cost, shares, load_start, load_end));
    levels::commit_together(outputs);
    // The race is honest only if both solve the same discrete problem, to round-off.
    for (const auto& row : race)
        if (!row.agree)
            throw std::runtime_error("race at N_p = " + std::to_string(row.intervals) +
                                     ": ours and the baseline differ beyond the agreement bound (see " +
                                     options.output + ")");
    return 0;
}

}  // namespace bench
