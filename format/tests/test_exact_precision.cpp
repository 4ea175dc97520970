#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "exact_precision.hpp"
#include "levels_file.hpp"
#include "precision.hpp"

using levels::Precision;

namespace {

levels::LevelsTable parse(const std::string& text) {
    std::istringstream in(text);
    return levels::read_levels(in, "t.levels");
}

}  // namespace

TEST_CASE("holds_exactly agrees with an exact rational reference", "[exact_precision]") {
    // Verdicts for double, long-double, float128, 50, 100 from
    //   /usr/bin/python3 format/tests/reference/exact_precision_reference.py
    // (exact fractions rounded to 53, 64, 113, 168 and 334 bits, printed by Python's Decimal).
    const std::vector<std::pair<std::string, std::string>> reference = {
        {"0.1", "1 1 1 1 1"},
        {"1.00000000000000000000000000000000001", "0 0 0 1 1"},
        {"3.33333333333333333333333333333333317e-01", "0 0 1 1 1"},
        {"1.64872127070012814684865078781416358e+00", "0 0 1 1 1"},
        {"1.648721270700128146848650787814163571653776100710148011575", "0 0 0 0 1"},
        {"1.2500000000000000000000000000000000000000000000000000000000", "1 1 1 1 1"},
        {"0.51234567890123456", "0 1 1 1 1"},
        {"5.1234567890123456e-01", "0 1 1 1 1"},
        {"0.1000000000000000055511151231257827021181583404541015625", "0 0 0 0 1"},
        {"1.00000000000000000000000000000000000000000000000000001", "0 0 0 0 1"},
        {"1.0000000000000000000000000000000000000000000000000000000000001", "0 0 0 0 1"},
        {"2.33333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333"
         "333333333333333",
         "0 0 0 0 0"},
        {"3.3333333333333331e-1", "1 1 1 1 1"},
        {"3.33333333333333333342e-1", "0 1 1 1 1"},
        {"3.33333333333333333333333333333333317e-1", "0 0 1 1 1"},
        {"3.3333333333333333333333333333333333333333333333333378e-1", "0 0 0 1 1"},
        {"3.333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333381e-"
         "1",
         "0 0 0 0 1"},
    };
    const Precision types[] = {Precision::double_, Precision::long_double, Precision::float128, Precision::digits50,
                               Precision::digits100};
    for (const auto& [token, verdicts] : reference) {
        for (int t = 0; t < 5; ++t) {
            INFO(token << " in " << levels::precision_name(types[t]));
            CHECK(levels::holds_exactly(types[t], token) == (verdicts[2 * t] == '1'));
        }
    }
}

TEST_CASE("the narrowest exact type for a table's columns", "[exact_precision]") {
    // A binary128 solver's file: its 36-digit prints hold in binary128 (reference above).
    const auto solver = parse(
        "Np h v\n"
        "8 1.25000000000000000000000000000000000e-01 3.33333333333333333333333333333333317e-01\n"
        "16 6.25000000000000000000000000000000000e-02 1.64872127070012814684865078781416358e+00\n");
    const auto quad = levels::narrowest_exact_precision(solver, {"h", "v"});
    CHECK(quad.precision == Precision::float128);
    CHECK(quad.exact);
    CHECK(quad.deciding.empty());
    CHECK(quad.note().empty());

    // A 36-digit decimal that is no binary128 value needs 50 digits, and the choice says where it is.
    const auto decimal36 = parse("h v\n0.5 1.5\n0.25 1.00000000000000000000000000000000001\n");
    const auto wider = levels::narrowest_exact_precision(decimal36, {"h", "v"});
    CHECK(wider.precision == Precision::digits50);
    CHECK(wider.exact);
    CHECK(wider.deciding == "column 'v', line 3: '1.00000000000000000000000000000000001' (36 significant digits)");

    // 58 digits: 100; 120 digits: no type holds them, the widest is chosen and the note says so.
    const auto long_digits = parse("h v\n0.5 1.648721270700128146848650787814163571653776100710148011575\n");
    CHECK(levels::narrowest_exact_precision(long_digits, {"v"}).precision == Precision::digits100);
    const std::string digits120 = "2." + std::string(119, '3');
    const auto too_long = parse("h v\n0.5 1.5\n0.25 " + digits120 + "\n");
    const auto rounded = levels::narrowest_exact_precision(too_long, {"h", "v"});
    CHECK(rounded.precision == Precision::digits100);
    CHECK(!rounded.exact);
    CHECK(rounded.inexact == "column 'v', line 3: '2.33333333333333333333333333333333333333'... (121 bytes) "
                             "(120 significant digits)");
    CHECK(rounded.note() == "the widest type (100 digits) rounds " + rounded.inexact);

    // Command-line values count too, and the narrowest type asked for is where the search starts.
    const auto small = parse("h v\n0.5 1.5\n0.25 1.25\n");
    CHECK(levels::narrowest_exact_precision(small, {"h", "v"}, {}, Precision::double_).precision == Precision::double_);
    const auto with_exact =
        levels::narrowest_exact_precision(small, {"h", "v"}, {{"--exact", "1.00000000000000000000000000000000001"}});
    CHECK(with_exact.precision == Precision::digits50);
    CHECK(with_exact.deciding == "--exact '1.00000000000000000000000000000000001' (36 significant digits)");

    // A forced type: the first value it does not hold.
    CHECK(levels::first_inexact_value(Precision::double_, solver, {"h", "v"}) ==
          std::string("column 'v', line 2: '3.33333333333333333333333333333333317e-01' (36 significant digits)"));
    CHECK(!levels::first_inexact_value(Precision::float128, solver, {"h", "v"}));
    // A column the file does not have is the reader's error.
    CHECK_THROWS_AS(levels::narrowest_exact_precision(small, {"w"}), levels::InputError);
}

TEST_CASE("words, zeros and values out of range are not a question of digits", "[exact_precision]") {
    // column<Real>() reports them; the precision choice does not widen the type for them.
    CHECK(levels::holds_exactly(Precision::float128, "NA"));
    CHECK(levels::holds_exactly(Precision::float128, "0.000000000000000000000000000000000000000000000000"));
    CHECK(levels::holds_exactly(Precision::float128, "1.00000000000000000000000000000000001e5000"));
    CHECK(levels::narrowest_exact_precision(std::vector<std::string>{"1e5000", "0", "x"}).precision ==
          Precision::float128);
}
