// The rre program through its library: command line, output format, precision selection and the
// error contract. End-to-end exit codes and files are checked by cli_contract.sh.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "levels_file.hpp"
#include "near.hpp"
#include "precision.hpp"
#include "program.hpp"
#include "program_harness.hpp"
#include "rre_app.hpp"

using levels::float128;
using levels::real100;
using testing::run_rre;
using testing::lines_of;
using testing::words;

namespace {

// "ok" or the message main() would print after "rre: error: ", with the exit code in front.
std::string outcome(const std::string& arguments, const std::string& levels_text) {
    try {
        (void)run_rre(arguments, levels_text);
    } catch (const levels::UsageError& error) {
        return std::string("2 ") + error.what();
    } catch (const levels::InputError& error) {
        return "1 " + error.where_and_what();
    }
    return "ok";
}


// Levels of v = L + h^2/2 - h^4/3 at h = 1/2^k, written with format_real<Real> (so with the
// type's round-trip digits), under a provenance line of our own.
template <class Real>
std::string polynomial_levels(const Real& limit, int levels_count, bool with_np = true) {
    std::string text = "# gen poly; type test; digits " + std::to_string(levels::round_trip_digits<Real>()) + "\n";
    text += with_np ? "# columns: Np h v exact\n" : "# columns: h v exact\n";
    for (int k = 1; k <= levels_count; ++k) {
        const Real h = Real(1) / (1L << k);
        const Real v = limit + h * h / 2 - h * h * h * h / 3;
        if (with_np) text += std::to_string(1L << k) + " ";
        text += levels::format_real(h) + " " + levels::format_real(v) + " " + levels::format_real(limit) + "\n";
    }
    return text;
}

const std::string four_levels = polynomial_levels<float128>(float128(1) / 3, 4);

// "; sph_rre 2.0.0": every provenance line ends with the project and its version.
std::string version_suffix() { return std::string("; ") + cli::version_text(); }

}  // namespace

TEST_CASE("the output is a levels file with provenance, input line and the documented columns", "[program]") {
    const std::string out = run_rre("t.levels --var v", four_levels);
    const auto lines = lines_of(out);
    // 4 comment lines (provenance, input, settings, noise level), the header, rows (g, m) for
    // m = 0 .. g: 1 + 2 + 3 + 4.
    REQUIRE(lines.size() == 5 + 10);
    CHECK(lines[0] == "# rre --var v --orders known --p0 2 --dp 2 t.levels; type float128; digits 36" + version_suffix());
    CHECK(lines[1] == "# input: gen poly; type test; digits 36");
    CHECK_THAT(lines[2], Catch::StartsWith("# q = 2.00000000000000000000000000000000000e+00; p_m = 2 + 2 m; "));
    CHECK_THAT(lines[3], Catch::StartsWith("# noise level of v per level, the estimated standard deviation"));
    CHECK(lines[4] == "Np h m value p_U psi_inf U diagnosis");
    // Sorted by level, then m; Np copied; NA where there are fewer than three values.
    const auto first = words(lines[5]);
    CHECK(first == std::vector<std::string>{"2", "5.00000000000000000000000000000000000e-01", "0",
                                            levels::format_real(float128(1) / 3 + float128(1) / 8 - float128(1) / 48),
                                            "NA", "NA", "NA", "NA"});
    std::vector<std::string> order;
    for (std::size_t i = 5; i < lines.size(); ++i) {
        const auto cells = words(lines[i]);
        order.push_back(cells[0] + ":" + cells[2]);
    }
    CHECK(order == std::vector<std::string>{"2:0", "4:0", "4:1", "8:0", "8:1", "8:2", "16:0", "16:1", "16:2", "16:3"});
    // The output reads back as a levels file, and is identical from run to run.
    std::istringstream again(out);
    const auto table = levels::read_levels(again, "out");
    CHECK(table.rows.size() == 10);
    CHECK(run_rre("t.levels --var v", four_levels) == out);
    // Known orders 2, 4 remove both terms: m = 2 is the limit (to round-off).
    const auto value = table.column<float128>("value");
    CHECK(testing::near_relative(value[5], float128(1) / 3, float128(8) * testing::epsilon<float128>()));
}

TEST_CASE("an exact solution adds error, abs_error and p_E; no Np column labels the levels as levels", "[program]") {
    const std::string text = polynomial_levels<float128>(float128(1) / 3, 4, false);
    const auto column_lines = [](const std::string& out) { return lines_of(out)[4]; };
    const std::string by_column = run_rre("--var v --exact-column exact", text);
    CHECK(column_lines(by_column) == "level h m value p_U psi_inf U error abs_error p_E diagnosis");
    CHECK(words(lines_of(by_column)[5])[0] == "1");
    CHECK(words(lines_of(by_column).back())[0] == "4");
    // --exact with the same value in full gives the same rows.
    const std::string by_value = run_rre("--var v --exact " + levels::format_real(float128(1) / 3), text);
    const auto a = lines_of(by_column), b = lines_of(by_value);
    CHECK(std::vector<std::string>(a.begin() + 3, a.end()) == std::vector<std::string>(b.begin() + 3, b.end()));
    CHECK(a[0] == "# rre --var v --orders known --p0 2 --dp 2 --exact-column exact -; type float128; digits 36" +
                      version_suffix());
}

TEST_CASE("the working precision is the narrowest type that holds every value read exactly", "[program][precision]") {
    // polynomial_levels: h = 2^-k and v = L + h^2/2 - h^4/3 with L = 1/3 rounded to the type, so
    // v is a short binary fraction at every level (7/16, 93/256, ...), which every type holds
    // however many digits it is written with; the exact column is L itself, the type's 1/3.
    CHECK_THAT(lines_of(run_rre("--var v", four_levels))[0], Catch::EndsWith("; type float128; digits 36" + version_suffix()));
    const std::string fifty = polynomial_levels<levels::real50>(levels::real50(1) / 3, 4);    // 53 digits
    const std::string hundred = polynomial_levels<real100>(real100(1) / 3, 4);               // 103 digits
    CHECK_THAT(lines_of(run_rre("--var v", fifty))[0], Catch::EndsWith("; type float128; digits 36" + version_suffix()));
    // 1/3 in 53 digits is no binary128 value: 50 digits hold it; in 103 digits only 100 do.
    CHECK_THAT(lines_of(run_rre("--var v --exact-column exact", fifty))[0],
               Catch::EndsWith("; type 50; digits 53" + version_suffix()));
    CHECK_THAT(lines_of(run_rre("--var v --exact-column exact", hundred))[0],
               Catch::EndsWith("; type 100; digits 103" + version_suffix()));
    // A 40-digit cell (here in the exact column) counts when its column is read, not otherwise.
    std::string one_wide = four_levels;
    const std::string third = levels::format_real(float128(1) / 3);  // the exact column's 36 digits
    one_wide.replace(one_wide.find(third), third.size(), "3.333333333333333333333333333333333333333e-01");
    CHECK_THAT(lines_of(run_rre("--var v", one_wide))[0], Catch::EndsWith("; type float128; digits 36" + version_suffix()));
    CHECK_THAT(lines_of(run_rre("--var v --exact-column exact", one_wide))[0], Catch::EndsWith("; type 50; digits 53" + version_suffix()));
    // --precision forces a type, but not one that rounds a value read, and none narrower than
    // binary128 (it would only add round-off).
    CHECK_THAT(lines_of(run_rre("--var v --precision 100", four_levels))[0], Catch::EndsWith("; type 100; digits 103" + version_suffix()));
    CHECK(outcome("--var v --exact-column exact --precision float128", fifty) ==
          "2 --precision float128 does not hold column 'exact', line 3: '" + levels::format_real(levels::real50(1) / 3) +
              "' (53 significant digits) exactly (choose a wider type or omit --precision)");
    CHECK(outcome("--var v --precision double", four_levels) == "2 --precision double: expected float128, 50 or 100");
}

TEST_CASE("100-digit input is extrapolated in 100 digits", "[program][precision]") {
    using std::abs;
    using std::sqrt;
    const real100 limit = sqrt(real100(2));
    const std::string out = run_rre("--var v", polynomial_levels<real100>(limit, 6));
    std::istringstream in(out);
    const auto table = levels::read_levels(in, "out");
    CHECK(table.max_significant_digits("value") == 103);
    const auto value = table.column<real100>("value");
    // Two known-order steps remove h^2 and h^4: what is left is 100-digit round-off.
    const real100 last = value.back();  // g = 5, m = 5
    INFO(testing::show(last, limit));
    CHECK(testing::near_relative(last, limit, real100(64) * testing::epsilon<real100>()));
}

TEST_CASE("bad data are input errors naming the file and the line", "[program][errors]") {
    const std::string good = four_levels;
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    CHECK(outcome("--var nope", good) == "1 t.levels: no column 'nope' (columns are: Np h v exact)");
    CHECK(outcome("--var v --exact-column nope", good) == "1 t.levels: no column 'nope' (columns are: Np h v exact)");
    const std::string v4 = words(lines_of(good)[3])[2];  // v of the second row, line 4
    CHECK(outcome("--var v", replaced(v4, "abc")) == "1 t.levels:4: column 'v': 'abc': not a number");
    CHECK(outcome("--var v", replaced(v4, "nan")) == "1 t.levels:4: column 'v': 'nan': nan or inf is not allowed");
    CHECK(outcome("--var v", replaced(v4, "-inf")) == "1 t.levels:4: column 'v': '-inf': nan or inf is not allowed");
    CHECK(outcome("--var v", replaced(v4, "1e5000")) ==
          "1 t.levels:4: column 'v': '1e5000': number overflows the floating type");
    CHECK(outcome("--var v", replaced("\n16 ", "\n16x ")) == "1 t.levels:6: column 'Np': '16x': not a number");
    // The h column: order and duplicates; a varying ratio is data, not an error.
    CHECK_THAT(outcome("--var v", replaced("6.25000000000000000000000000000000000e-02", "5.0e-01")),
               Catch::StartsWith("1 t.levels:6: duplicate level: h = 5.0") && Catch::Contains("line 3"));
    // A level out of order is sorted in, not refused (test_input_forms.cpp checks the result).
    CHECK(outcome("--var v", replaced("6.25000000000000000000000000000000000e-02", "9.0e-01")) == "ok");
    for (const char* orders : {"known", "apparent"})
        CHECK(outcome(std::string("--var v --orders ") + orders,
                      replaced("6.25000000000000000000000000000000000e-02", "5.0e-02")) == "ok");
    // Without --var the file must have the default column, psi_mid; the message names the rest.
    CHECK(outcome("", good) == "1 t.levels: no column 'psi_mid', the default variable: name the column to extrapolate "
                               "with --var (columns are: Np h v exact)");
}

TEST_CASE("the levels must allow the requested extrapolation", "[program][errors]") {
    const std::string one = polynomial_levels<float128>(float128(1) / 3, 1);
    const std::string two = polynomial_levels<float128>(float128(1) / 3, 2);
    CHECK(outcome("--var v", one) ==
          "1 t.levels: one extrapolation with known orders needs 2 levels, the file has 1 (add levels, or pass --max-m 0 "
          "to tabulate only)");
    CHECK(outcome("--var v --max-m 0", one) == "ok");
    CHECK(outcome("--var v", two) == "ok");  // p_U is NA, the extrapolation exists
    CHECK_THAT(outcome("--var v --orders apparent", two), Catch::StartsWith("1 t.levels: one extrapolation with apparent orders needs 3 levels"));
    CHECK(outcome("--var v --max-m 4", four_levels) ==
          "1 t.levels: --max-m 4 with known orders needs 5 levels, the file has 4 (add finer levels or lower --max-m)");
    CHECK(outcome("--var v --max-m 2 --orders apparent", four_levels) ==
          "1 t.levels: --max-m 2 with apparent orders needs 5 levels, the file has 4 (add finer levels or lower --max-m)");
    // --max-m limits the rows: m = 0, 1 only.
    CHECK(lines_of(run_rre("--var v --max-m 1", four_levels)).size() == 5 + 7);
}

TEST_CASE("bad command lines are usage errors", "[program][errors]") {
    auto usage = [](const std::string& arguments) {
        try {
            (void)rre::parse_command_line(words(arguments));
        } catch (const levels::UsageError& error) {
            return std::string(error.what());
        }
        return std::string("accepted");
    };
    CHECK(usage("--bogus") == "unrecognised option '--bogus' (run rre --help)");
    CHECK(usage("a.levels b.levels") == "too many arguments: rre takes at most 1 FILE (run rre --help)");
    CHECK(usage("--var") == "the required argument for option '--var' is missing (run rre --help)");
    CHECK(usage("--orders guess") == "--orders guess: expected known or apparent");
    CHECK(usage("--p0 0") == "--p0 0: the first order must be positive");
    CHECK(usage("--p0 two") == "--p0 two: not a number");
    CHECK(usage("--dp -1") == "--dp -1: the order increment must not be negative");
    CHECK(usage("--exact 1 --exact-column e") ==
          "--exact and --exact-column exclude each other: give the exact solutions one way");
    CHECK(usage("--exact nan") == "--exact nan: nan or inf is not allowed");
    CHECK(usage("--max-m -1") == "--max-m -1: must be between 0 and 100000");
    CHECK(usage("--max-m x") == "--max-m 'x': expected a whole number");
    // The type's name is checked with the table: still a usage error.
    CHECK(outcome("--var v --precision quad", four_levels) ==
          "2 --precision quad: expected float128, 50 or 100");
    CHECK(usage("--var a --var b") == "accepted");  // several variables in one run, in every mode
    CHECK(usage("--var a,b --exact 1") ==
          "with 2 --var, give as many exact solutions (one per --var, in the same order) or none; got 1");
    CHECK(usage("--var a, --best") == "--var 'a,': an empty column name");
    CHECK(usage("--best --lsq") == "--best, --gci and --lsq exclude each other: choose one");
    CHECK(usage("--lsq --p0 1") == "accepted");  // the formal order of Eca and Hoekstra's procedure
    CHECK(usage("--lsq --dp 1") == "--lsq does not use --dp (the procedure fits its own orders; --p0 gives it the formal order)");
    CHECK(usage("--format html") == "--format html: expected text, csv or json");
    CHECK(usage("--order-tolerance 0") == "--order-tolerance 0: must be positive");
    CHECK(usage("--ratio-tolerance 2") == "--ratio-tolerance 2: must be below 1");
    CHECK(usage("--format latex") == "--format latex applies to --gci reports only (others: text, csv, json)");
    CHECK(usage("--gci --format html") == "--format html: expected text, csv or json, markdown or latex");
    CHECK(usage("--exact -1.5 -") == "accepted");  // a negative value is a value, "-" is standard input
    CHECK(rre::parse_command_line(words("--help")).help);
    // A value too large for the working type is found once the type is known.
    CHECK(outcome("--var v --exact 1e5000", four_levels) == "2 --exact 1e5000: number overflows the floating type");
}

TEST_CASE("a missing file is an input error", "[program][errors]") {
    try {
        (void)levels::read_levels_file("/nonexistent/x.levels");
        FAIL("expected an InputError");
    } catch (const levels::InputError& error) {
        // The system's reason, strerror(ENOENT) in glibc.
        CHECK(error.where_and_what() == "/nonexistent/x.levels: cannot open file: No such file or directory (check the path)");
    }
}
