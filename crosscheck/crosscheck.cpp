// crosscheck: independent double-precision GSL checks of the binary128 solver and of rre. It
// re-derives the SPH matrix from the paper's kernel formulas (sph_double.cpp), runs the solver and
// rre as a user would, reads their files with the levels-file library and writes a deterministic
// summary table (text and LaTeX booktabs).
//
//   (a) tridiag:   fields from gsl_linalg_solve_tridiag vs the solver's --field output;
//   (b) trapezoid: psi_mean from gsl_interp_linear + gsl_interp_eval_integ on that field vs the
//                  solver's psi_mean column;
//   (c) analytic/error: Psi(1/2), Psi_mean from gsl_sf_exp, gsl_sf_sin, gsl_integration_qag vs
//                  the exact_* columns, and E = exact - psi vs E computed from the GSL values;
//   (d) romberg:   gsl_integration_romberg vs rre's known-order RRE (p_m = 2, 4, 6, ...) on the
//                  composite trapezoid values of the same integrand.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_sf_exp.h>

#include "atomic_file.hpp"
#include "errors.hpp"
#include "format/table_text.hpp"
#include "levels_file.hpp"
#include "options.hpp"
#include "precision.hpp"
#include "program.hpp"
#include "run_program.hpp"
#include "sph_double.hpp"

using crosscheck::Case;
using crosscheck::Kernel;
using levels::float128;

namespace {

// Tolerances. The solves and the quadratures are double precision, good to about 1e-13 relative
// after iterative refinement; the two with a derivation say why.
constexpr double tol_tridiag = 1e-13;
constexpr double tol_trapezoid = 1e-14;
// Psi_mid of case III is exp(-pi^2): the argument pi^2 carries ~2e-15 absolute rounding in
// double, hence ~2e-15 relative in the value. 1e-14 leaves a factor 5.
constexpr double tol_analytic = 1e-14;
// E = Psi - psi in double differs from the binary128 E by the roundings of Psi (GSL, ~2 units in
// the last place u = 2^-53), of psi to double (u) and of E itself (u |E|): about 4 u |Psi| =
// 2 eps |Psi| <= 7.7e-16 for |Psi| <= e - 1. Over |E| > 1e-12 that is a relative
// deviation below 7.7e-4; 1e-3 is the bound rounded up.
constexpr double error_floor = 1e-12;
constexpr double tol_error = 1e-3;
constexpr double tol_romberg = 1e-13;

struct Row {
    std::string check, case_label, compared, compared_tex, levels;
    double deviation = 0;
    bool defined = false;  // false: nothing was compared (then the check fails)
    double tolerance = 0;
    bool pass() const { return defined && deviation <= tolerance; }
};

// 3 significant digits, e.g. "3.21e-14"; the table must be byte-for-byte reproducible.
std::string sci3(double value) { return levels::scientific_text(value, 3); }
std::string tol_text(double value) { return levels::scientific_text(value, 1); }

struct Options {
    std::string solver, rre, work, txt, tex;
    int field_min = 3, field_max = 12, steady_max = 16, unsteady_max = 12, romberg_levels = 13;
    bool plain = false;  // no refinement: shows the plain double solve's round-off
    // Per case ("I"): the kernel of its levels file and the file. Both kernels give one system
    // (the solver's kernel-identity check proves it level by level), so one kernel per case is
    // checked; without --levels-file the cubic spline, the paper's figures' kernel.
    std::map<std::string, std::pair<Kernel, std::string>> levels_files;
};

Case parse_case(const std::string& text) {
    if (const auto c = sph::parse_heat_case(text)) return *c;
    throw levels::UsageError("unknown case '" + text + "' (use I, II or III)");
}

Kernel parse_kernel(const std::string& text) {
    if (text == "cubic") return Kernel::cubic;
    if (text == "quartic") return Kernel::quartic;
    throw levels::UsageError("unknown kernel '" + text + "' (use cubic or quartic)");
}

// The options, or nothing after --help / --version.
std::optional<Options> parse_options(const std::vector<std::string>& arguments) {
    Options o;
    std::vector<std::string> files;
    long field_min = o.field_min, field_max = o.field_max, steady_max = o.steady_max, unsteady_max = o.unsteady_max,
         romberg_levels = o.romberg_levels;
    cli::Options options("crosscheck",
                         "usage: crosscheck --solver PROGRAM --rre PROGRAM --work DIR [--levels-file CASE:KERNEL:PATH]...\n"
                         "                  [--txt FILE] [--tex FILE] [--field-min G] [--field-max G] [--plain] ...",
                         "Independent double-precision checks with GSL of the binary128 solver and of rre.");
    options.text("solver", o.solver, "PROGRAM", "the solver program (build/bin/solver)")
        .text("rre", o.rre, "PROGRAM", "the rre program (build/bin/rre)")
        .text("work", o.work, "DIR", "directory for the programs' outputs (created)")
        .text("txt", o.txt, "FILE", "write the text table here (default: standard output)")
        .text("tex", o.tex, "FILE", "write the LaTeX booktabs table here")
        .integer("field-min", field_min, 2, 20, "G", "first level g of the field checks (N_p = 2^g), default 3")
        .integer("field-max", field_max, 2, 20, "G", "last level of the field checks, default 12 (N_p = 4096)")
        .integer("steady-max", steady_max, 2, 20, "G", "last level of the cases I, II levels files, default 16")
        .integer("unsteady-max", unsteady_max, 2, 16, "G", "last level of the case III levels file, default 12")
        .integer("romberg-levels", romberg_levels, 3, 25, "N", "trapezoid levels N = 1 .. 2^(n-1), default 13")
        .flag("plain", o.plain, "plain double solves, no iterative refinement (the table then shows their round-off)")
        .texts("levels-file", files, "CASE:KERNEL:PATH",
               "use this levels file (e.g. a committed one) instead of running the solver; its kernel is the "
               "one the field checks use for that case")
        .require("solver")
        .require("rre")
        .require("work");
    if (options.parse(arguments) == cli::Options::Outcome::done) return std::nullopt;
    o.field_min = static_cast<int>(field_min);
    o.field_max = static_cast<int>(field_max);
    o.steady_max = static_cast<int>(steady_max);
    o.unsteady_max = static_cast<int>(unsteady_max);
    o.romberg_levels = static_cast<int>(romberg_levels);
    for (const auto& spec : files) {
        const auto first = spec.find(':');
        const auto second = first == std::string::npos ? first : spec.find(':', first + 1);
        if (second == std::string::npos)
            throw levels::UsageError("--levels-file '" + spec + "': expected CASE:KERNEL:PATH");
        const Case c = parse_case(spec.substr(0, first));
        const Kernel k = parse_kernel(spec.substr(first + 1, second - first - 1));
        o.levels_files[sph::heat_case_name(c)] = {k, spec.substr(second + 1)};
    }
    if (o.field_min > o.field_max) throw levels::UsageError("--field-min must not exceed --field-max");
    if (o.steady_max < o.field_max || o.unsteady_max < o.field_max)
        throw levels::UsageError("--steady-max and --unsteady-max must reach --field-max");
    return o;
}

std::string levels_range(int np_first, int np_last) { return std::to_string(np_first) + ".." + std::to_string(np_last); }

long to_long(double value, const levels::LevelsTable& table, std::size_t row) {
    const double rounded = std::nearbyint(value);
    if (rounded != value || rounded < 1)
        throw levels::InputError(table.source, table.row_lines[row], "Np is not a positive integer");
    return static_cast<long>(rounded);
}

// Index of the row with N_p == np; throws if absent.
std::size_t row_of(const levels::LevelsTable& table, const std::vector<double>& np_column, long np) {
    for (std::size_t r = 0; r < np_column.size(); ++r)
        if (to_long(np_column[r], table, r) == np) return r;
    throw levels::InputError(table.source, 0, "no row with Np = " + std::to_string(np));
}

double max_abs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::fabs(x));
    return m;
}

struct CaseResults {
    double tridiag = 0, trapezoid = 0, analytic = 0, error = 0;
    int fields = 0, error_values = 0, error_total = 0;
    long np_first = 0, np_last = 0;  // levels file range
};

void check_case(const Options& o, Case c, Kernel k, CaseResults& res) {
    const std::string tag = std::string("case-") + sph::heat_case_name(c) + "-" + crosscheck::kernel_name(k);
    const int last = c == Case::III ? o.unsteady_max : o.steady_max;

    std::string levels_path;
    const auto given = o.levels_files.find(sph::heat_case_name(c));
    if (given != o.levels_files.end()) {
        levels_path = given->second.second;
    } else {
        levels_path = o.work + "/" + tag + ".levels";
        crosscheck::run_program({o.solver, "--case", sph::heat_case_name(c), "--kernel", crosscheck::kernel_name(k),
                                 "--levels", std::to_string(o.field_min) + ":" + std::to_string(last),
                                 "--precision", "float128", "-o", levels_path},
                                o.work + "/" + tag + ".levels.stderr");
    }
    const levels::LevelsTable table = levels::read_levels_file(levels_path);
    const auto np = table.column<double>("Np");
    const auto psi_mean = table.column<double>("psi_mean");

    // (a) and (b), level by level.
    for (int g = o.field_min; g <= o.field_max; ++g) {
        const long n = 1L << g;
        const std::string field_path = o.work + "/" + tag + "-field-" + std::to_string(g) + ".txt";
        crosscheck::run_program({o.solver, "--case", sph::heat_case_name(c), "--kernel", crosscheck::kernel_name(k),
                                 "--levels", std::to_string(g) + ":" + std::to_string(g), "--field",
                                 "--precision", "float128", "-o", field_path},
                                field_path + ".stderr");
        const levels::LevelsTable field = levels::read_levels_file(field_path);
        const auto x = field.column<double>("x");
        const auto psi = field.column<double>("psi");
        if (static_cast<long>(x.size()) != n + 1)
            throw levels::InputError(field_path, 0, "expected " + std::to_string(n + 1) + " particles, got " +
                                                        std::to_string(x.size()));
        for (std::size_t i = 0; i < x.size(); ++i)
            if (x[i] != static_cast<double>(i) / static_cast<double>(n))  // exact: n is a power of 2
                throw levels::InputError(field_path, field.row_lines[i], "x is not i/Np");
        const std::vector<double> mine = crosscheck::solve_field(c, k, static_cast<int>(n), !o.plain);
        double diff = 0;
        for (std::size_t i = 0; i < psi.size(); ++i) diff = std::max(diff, std::fabs(mine[i] - psi[i]));
        // Case III is measured against the size of its data, max |psi(x, 0)| = sin(pi/2) = 1: the
        // field decays by e^{-pi^2} = 5.2e-5 to t = 1, but the double round-off of the initial
        // values and of every step lives in modes that Crank-Nicolson with dt/h^2 = N_p >> 1
        // hardly damps (amplification near -1), so relative to the t = 1 field double precision
        // cannot do better than about eps e^{pi^2} = 4e-12.
        const double scale = c == Case::III ? 1.0 : max_abs(psi);
        res.tridiag = std::max(res.tridiag, diff / scale);

        const double mean_gsl = crosscheck::trapezoid_gsl(x, psi);
        const double mean_solver = psi_mean[row_of(table, np, n)];
        res.trapezoid = std::max(res.trapezoid, std::fabs(mean_gsl - mean_solver) / std::fabs(mean_solver));
        ++res.fields;
    }

    // (c) on every row of the levels file.
    const struct {
        const char* psi;
        const char* exact;
        double gsl;
    } variables[] = {{"psi_mid", "exact_mid", crosscheck::exact_mid(c)},
                     {"psi_mean", "exact_mean", crosscheck::exact_mean(c)}};
    for (const auto& v : variables) {
        const auto psi128 = table.column<float128>(v.psi);
        const auto exact128 = table.column<float128>(v.exact);
        for (std::size_t r = 0; r < psi128.size(); ++r) {
            const double exact = static_cast<double>(exact128[r]);
            res.analytic = std::max(res.analytic, std::fabs(exact - v.gsl) / std::fabs(v.gsl));
            const double e_project = static_cast<double>(float128(exact128[r] - psi128[r]));  // E = Psi - psi
            ++res.error_total;
            if (std::fabs(e_project) <= error_floor) continue;
            const double e_gsl = v.gsl - static_cast<double>(psi128[r]);
            res.error = std::max(res.error, std::fabs(e_gsl - e_project) / std::fabs(e_project));
            ++res.error_values;
        }
    }
    const long first = to_long(np.front(), table, 0), final_np = to_long(np.back(), table, np.size() - 1);
    res.np_first = res.np_first == 0 ? first : std::min(res.np_first, first);
    res.np_last = std::max(res.np_last, final_np);
}

// (d) One integrand: the trapezoid values T(N), N = 1, 2, 4, ..., built exactly as GSL's Romberg
// builds R(i, 0), written as a levels file, extrapolated by rre with p_m = 2, 4, 6, ...; rre's
// value at level i, m = i is compared with gsl_integration_romberg's R(i, i).
double romberg_check(const Options& o, const std::string& name, double (*f)(double, void*), double a, double b) {
    gsl_function fn;
    fn.function = f;
    fn.params = nullptr;
    const int n = o.romberg_levels;
    std::vector<double> trapezoid(n);
    double h = 0.5 * (b - a);
    trapezoid[0] = h * (f(a, nullptr) + f(b, nullptr));
    for (int i = 1; i < n; ++i) {
        double sum = 0;
        for (long j = 1; j < (1L << i); j += 2) sum += f(a + j * h, nullptr);
        trapezoid[i] = sum * h + 0.5 * trapezoid[i - 1];
        h *= 0.5;
    }
    levels::LevelsWriter writer("crosscheck: composite trapezoid rule of " + name +
                                    ", double; type double; digits 17",
                                {"Np", "h", "trapezoid"});
    for (int i = 0; i < n; ++i)
        writer.row({std::to_string(1L << i), levels::format_real((b - a) / static_cast<double>(1L << i)),
                    levels::format_real(trapezoid[i])});
    const std::string in_path = o.work + "/romberg-" + name + ".levels";
    const std::string out_path = o.work + "/romberg-" + name + ".rre";
    levels::write_file_atomically(in_path, writer.text());
    crosscheck::run_program({o.rre, in_path, "--var", "trapezoid", "--orders", "known", "--p0", "2", "--dp", "2",
                             "-o", out_path},
                            out_path + ".stderr");
    const levels::LevelsTable out = levels::read_levels_file(out_path);
    const auto np = out.column<double>("Np");
    const auto m = out.column<double>("m");
    std::vector<std::string> values;
    for (const auto& row : out.rows) values.push_back(row[out.column_index("value")]);

    double deviation = 0;
    gsl_integration_romberg_workspace* w = nullptr;
    for (int i = 0; i < n; ++i) {
        double gsl_value = 0;
        size_t neval = 0;
        w = gsl_integration_romberg_alloc(static_cast<size_t>(i) + 1);
        // epsabs = epsrel = 0: never "converged", so GSL returns R(i, i) with GSL_EMAXITER.
        const int status = gsl_integration_romberg(&fn, a, b, 0, 0, &gsl_value, &neval, w);
        gsl_integration_romberg_free(w);
        if (status != GSL_SUCCESS && status != GSL_EMAXITER)
            throw std::runtime_error(std::string("gsl_integration_romberg: ") + gsl_strerror(status));
        bool found = false;
        for (std::size_t r = 0; r < np.size(); ++r) {
            if (np[r] != static_cast<double>(1L << i) || m[r] != i) continue;
            double rre_value = 0;
            if (levels::parse_real(values[r], rre_value) != levels::NumberProblem::none)
                throw levels::InputError(out_path, out.row_lines[r], "value '" + values[r] + "' is not a number");
            deviation = std::max(deviation, std::fabs(rre_value - gsl_value) / std::fabs(gsl_value));
            found = true;
        }
        if (!found)
            throw levels::InputError(out_path, 0, "no row with Np = " + std::to_string(1L << i) + " and m = " +
                                                      std::to_string(i));
    }
    return deviation;
}

double integrand_exp(double x, void*) { return gsl_sf_exp(x); }
double integrand_runge(double x, void*) { return 1 / (1 + x * x); }

std::string latex_number(const std::string& sci) {  // "3.21e-14" -> "$3.21\times10^{-14}$"
    const auto e = sci.find('e');
    std::string mantissa = sci.substr(0, e);
    int exponent = std::stoi(sci.substr(e + 1));
    if (mantissa == "1") return "$10^{" + std::to_string(exponent) + "}$";
    return "$" + mantissa + "\\times10^{" + std::to_string(exponent) + "}$";
}

void write_tables(const Options& o, const std::vector<Row>& rows) {
    std::vector<std::vector<std::string>> cells;
    for (const auto& r : rows)
        cells.push_back({r.check, r.case_label, r.compared, r.levels, r.defined ? sci3(r.deviation) : "NA",
                         tol_text(r.tolerance), r.pass() ? "pass" : "FAIL"});
    levels::LevelsWriter writer(
        "crosscheck: independent double-precision GSL checks of solver (binary128) and rre; " +
            std::string(cli::version_text()),
        {"check", "case", "compared", "levels", "max_deviation", "tolerance", "result"});
    writer.comment("tridiag: max_i |psi_gsl - psi| / max_i |psi| over each field (case III: / max psi(x,0) = 1),");
    writer.comment("  psi from solver --field; psi_gsl refined by iterative refinement unless --plain");
    writer.comment("trapezoid: |T_gsl - psi_mean| / |psi_mean|, T_gsl = gsl_interp_eval_integ (linear) on the field");
    writer.comment("analytic: |Psi_file - Psi_gsl| / |Psi_gsl| for exact_mid and exact_mean");
    writer.comment("error: |E_gsl - E| / |E| with E = exact - psi (binary128) and E_gsl = Psi_gsl - psi, where |E| > 1e-12");
    writer.comment("romberg: |R_rre(i,i) - R_gsl(i,i)| / |R_gsl(i,i)|, rre --orders known --p0 2 --dp 2");
    writer.comment("levels: the range of N_p compared (and the kernel of the field checks)");
    for (const auto& c : cells) writer.row(c);
    levels::write_file_atomically(o.txt.empty() ? "-" : o.txt, writer.text());

    if (o.tex.empty()) return;
    std::ostringstream tex;
    // A whole float, as the other generated tables of the report (paper/main.tex inputs it).
    tex << "% Generated by crosscheck (crosscheck/crosscheck.cpp); do not edit.\n"
           "% Needs booktabs and array.\n"
           "\\begin{table}[htbp]\n\\centering\n"
           "\\caption{Independent cross-checks in double precision with GSL. The program re-derives "
           "the SPH matrix from the kernels (Eq.~19--22) and compares with the binary128 solver and with "
           "\\texttt{rre}. Deviations: \\emph{tridiag}, $\\max_i|\\psi^\\mathrm{GSL}_i-\\psi_i|/\\max_i|\\psi_i|$ "
           "over each field (case III over $\\max\\psi(x,0)=1$: the round-off of double precision is not damped "
           "by Crank--Nicolson while the solution decays by $e^{-\\pi^2}$); the double solves are refined "
           "iteratively with compensated residuals, since one elimination alone carries "
           "$O(N_p^2\\varepsilon)$ round-off; \\emph{trapezoid}, \\emph{analytic}, \\emph{error} and "
           "\\emph{romberg}: relative deviations of the quantity named. The error tolerance $10^{-3}$ is the "
           "double rounding of $\\Psi$ and $\\psi$ (about $2\\varepsilon|\\Psi|$, $\\varepsilon = 2^{-52}$) over "
           "$|E| > 10^{-12}$.}\n"
           "\\label{tab:crosscheck}\n"
           "{\\small\\setlength\\tabcolsep{4pt}\n"
           "\\begin{tabular}{ll>{\\raggedright\\arraybackslash}p{0.34\\textwidth}"
           ">{\\raggedright\\arraybackslash}p{0.15\\textwidth}lll}\n\\toprule\n"
           "Check & Case & Compared & Levels ($N_p$) & Max.\\ deviation & Tolerance & Result \\\\\n\\midrule\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& c = cells[i];
        std::string levels_tex = rows[i].levels;
        const auto dots = levels_tex.find("..");
        if (dots != std::string::npos) levels_tex.replace(dots, 2, "--");
        tex << c[0] << " & " << (c[1] == "NA" ? "--" : c[1]) << " & " << rows[i].compared_tex << " & " << levels_tex
            << " & " << (rows[i].defined ? latex_number(c[4]) : "NA") << " & " << latex_number(c[5]) << " & "
            << c[6] << " \\\\\n";
    }
    tex << "\\bottomrule\n\\end{tabular}\\par}\n\\end{table}\n";
    levels::write_file_atomically(o.tex, tex.str());
}

int run(const Options& o) {
    ::mkdir(o.work.c_str(), 0755);  // an existing directory is fine; a real failure shows on first write
    gsl_set_error_handler_off();    // every GSL status is checked where it is returned
    std::vector<Row> rows;
    std::vector<Row> trap_rows, analytic_rows, error_rows;
    for (Case c : {Case::I, Case::II, Case::III}) {
        CaseResults res;
        const auto given = o.levels_files.find(sph::heat_case_name(c));
        const Kernel kernel = given != o.levels_files.end() ? given->second.first : Kernel::cubic;
        check_case(o, c, kernel, res);
        const std::string label = sph::heat_case_name(c);
        const std::string field_levels =
            levels_range(1 << o.field_min, 1 << o.field_max) + ", " + crosscheck::kernel_name(kernel);
        const std::string solve = o.plain ? "gsl_linalg_solve_tridiag" : "gsl_linalg_solve_tridiag + refinement";
        const std::string solve_tex =
            o.plain ? "\\texttt{gsl\\_linalg\\_solve\\_tridiag}" : "\\texttt{gsl\\_linalg\\_solve\\_tridiag}, refined";
        if (c == Case::III)
            rows.push_back({"tridiag", label, "psi(x,1): Crank-Nicolson, " + solve + " per step, / max psi(x,0)",
                            "$\\psi(x,1)$: Crank--Nicolson, " + solve_tex + " per step, over $\\max\\psi(x,0)$",
                            field_levels, res.tridiag, res.fields > 0, tol_tridiag});
        else
            rows.push_back({"tridiag", label, "psi(x): " + solve, "$\\psi(x)$: " + solve_tex, field_levels,
                            res.tridiag, res.fields > 0, tol_tridiag});
        trap_rows.push_back({"trapezoid", label, "psi_mean: gsl_interp_eval_integ (linear) on the field",
                             "$\\psi_\\mathrm{mean}$: \\texttt{gsl\\_interp\\_eval\\_integ} (linear) on the field",
                             field_levels, res.trapezoid, res.fields > 0, tol_trapezoid});
        analytic_rows.push_back({"analytic", label, "exact_mid, exact_mean: gsl_sf_exp, gsl_sf_sin, gsl_integration_qag",
                                 "$\\Psi(1/2)$, $\\Psi_\\mathrm{mean}$: \\texttt{gsl\\_sf\\_exp}, \\texttt{gsl\\_sf\\_sin}, "
                                 "\\texttt{gsl\\_integration\\_qag}",
                                 levels_range(res.np_first, res.np_last), res.analytic, res.error_total > 0,
                                 tol_analytic});
        error_rows.push_back({"error", label, "E = exact - psi (mid, mean) where |E| > 1e-12",
                              "$E = \\Psi - \\psi$ ($\\psi(1/2)$, $\\psi_\\mathrm{mean}$) where $|E| > 10^{-12}$",
                              levels_range(res.np_first, res.np_last) + ", " + std::to_string(res.error_values) +
                                  " of " + std::to_string(res.error_total) + " values",
                              res.error, res.error_values > 0, tol_error});
    }
    rows.insert(rows.end(), trap_rows.begin(), trap_rows.end());
    rows.insert(rows.end(), analytic_rows.begin(), analytic_rows.end());
    rows.insert(rows.end(), error_rows.begin(), error_rows.end());
    const std::string romberg_levels = levels_range(1, 1 << (o.romberg_levels - 1));
    rows.push_back({"romberg", "NA", "int_0^1 exp(x) dx: rre (p_m = 2, 4, ...) vs gsl_integration_romberg",
                    "$\\int_0^1 e^x\\,dx$: \\texttt{rre}, $p_m = 2, 4, \\dots$, vs \\texttt{gsl\\_integration\\_romberg}",
                    romberg_levels, romberg_check(o, "exp", integrand_exp, 0, 1), true, tol_romberg});
    rows.push_back({"romberg", "NA", "int_0^1 dx/(1+x^2): rre (p_m = 2, 4, ...) vs gsl_integration_romberg",
                    "$\\int_0^1 dx/(1+x^2)$: \\texttt{rre}, $p_m = 2, 4, \\dots$, vs \\texttt{gsl\\_integration\\_romberg}",
                    romberg_levels, romberg_check(o, "runge", integrand_runge, 0, 1), true, tol_romberg});
    write_tables(o, rows);
    bool all = true;
    for (const auto& r : rows) all = all && r.pass();
    if (!all) {
        std::cerr << "crosscheck: error: " << (o.txt.empty() ? std::string("the table") : o.txt)
                  << ": a cross-check failed (see its FAIL rows)\n";
        return levels::exit_bad_data;
    }
    return levels::exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run_program("crosscheck", argc, argv, [](const std::vector<std::string>& arguments) {
        const std::optional<Options> options = parse_options(arguments);
        return options ? run(*options) : int(levels::exit_ok);
    });
}
