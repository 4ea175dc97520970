// Exact decimals: parsing, ordering, cutting, rounding and exact differences, on numbers whose
// answers follow from the digits alone.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "format/decimal.hpp"

using levels::Decimal;

namespace {
Decimal d(const char* text) { return levels::decimal_or_throw(text, "test"); }
}  // namespace

TEST_CASE("decimal: parsing keeps the digits and the exponent of the first one", "[decimal]") {
    const Decimal a = d("1.30E-11");
    CHECK(!a.zero);
    CHECK(a.digits == "130");
    CHECK(a.exponent == -11);
    const Decimal b = d("-0012.50");
    CHECK(b.negative);
    CHECK(b.digits == "1250");
    CHECK(b.exponent == 1);
    CHECK(d("-0.000e5").zero);
    CHECK(!d("-0.000e5").negative);  // zero has no sign
    for (const char* bad : {"NA", "nan", "inf", "1e5x", "1.2.3", "", "e5", "0x10", " 1"})
        CHECK_FALSE(levels::parse_decimal(bad));
    CHECK_THROWS_AS(levels::decimal_or_throw("NA", "a cell"), std::invalid_argument);
}

TEST_CASE("decimal: the paper's Table 1 cuts, it does not round", "[decimal]") {
    // NOTES' examples: 1.30644e-11 is printed 1.30E-11, 6.68906e-08 is printed 6.68E-08.
    CHECK(levels::scientific_truncated(d("1.30644e-11"), 3) == "1.30E-11");
    CHECK(levels::scientific_rounded(d("1.30644e-11"), 3) == "1.31E-11");
    CHECK(levels::scientific_truncated(d("6.68906e-08"), 3) == "6.68E-08");
    const levels::DigitAgreement a = levels::compare_printed(d("1.30E-11"), d("1.30644e-11"));
    CHECK(a.truncated);
    CHECK_FALSE(a.rounded);
    CHECK(a.printed == 3);
    CHECK(a.common == 3);
    // rounding carries into a new leading digit
    CHECK(levels::scientific_rounded(d("9.996"), 3) == "1.00E+01");
    CHECK(levels::scientific_truncated(d("-2.5e-300"), 1, 'e') == "-2e-300");
    CHECK(levels::upper_exponent("1.25e-01") == "1.25E-01");
}

TEST_CASE("decimal: exact differences of long numbers", "[decimal]") {
    // Table 5, case I: the exact-arithmetic value at N_p = 1024, m = 4 against e^{1/2}, both to 36
    // digits: the last five digits 19627 - 16357 = 3270 units of 1e-35.
    const Decimal gap = levels::subtract(d("1.64872127070012814684865078781416357"), d("1.64872127070012814684865078781419627"));
    CHECK(gap.negative);
    CHECK(gap.digits == "327");
    CHECK(gap.exponent == -32);
    CHECK(levels::scientific_rounded(levels::absolute(gap), 3, 'e') == "3.27e-32");
    // 1e-40 - 1 = -(0.999...9 with 40 nines)
    const Decimal n = levels::subtract(d("1e-40"), d("1"));
    CHECK(n.negative);
    CHECK(n.digits == std::string(40, '9'));
    CHECK(n.exponent == -1);
    CHECK(levels::subtract(d("0.1"), d("0.25")).digits == "15");
    CHECK(levels::subtract(d("-0.1"), d("0.25")).digits == "35");  // -0.35
    CHECK(levels::subtract(d("2.50"), d("2.5")).zero);
    CHECK(levels::same_value(d("2.50"), d("2.5")));
    CHECK(levels::compare_magnitude(d("-3e-5"), d("2.9e-5")) == 1);
    CHECK(levels::compare_magnitude(d("0"), d("1e-300")) == -1);
    CHECK(levels::to_long_double(d("3.27e-32")) == Approx(3.27e-32L).epsilon(1e-15));
    CHECK(levels::to_long_double(d("1e-4000")) > 0);  // long double reaches 1e-4951
}

TEST_CASE("compare_decimal orders decimals as written, digit by digit", "[decimal]") {
    using levels::compare_decimal;
    // Equal values written differently (derivation: the same rational number).
    CHECK(compare_decimal("1.5", "1.50e0") == 0);
    CHECK(compare_decimal("0.00123", "1.23e-3") == 0);
    CHECK(compare_decimal("-0", "0.000e5") == 0);
    CHECK(compare_decimal("+12", "1.2E+1") == 0);
    CHECK(compare_decimal(".5", "5.e-1") == 0);
    // Orders.
    CHECK(compare_decimal("1", "1.0000000000000000000000000000000000000000000000000000001") == -1);
    CHECK(compare_decimal("9e399", "1e400") == -1);
    CHECK(compare_decimal("1e-400", "1e-399") == -1);
    CHECK(compare_decimal("-2", "-1") == -1);
    CHECK(compare_decimal("-1", "0") == -1);
    CHECK(compare_decimal("0", "1e-9999") == -1);
    CHECK(compare_decimal("2.5e-01", "1.25e-01") == 1);
    CHECK(compare_decimal("999", "1e3") == -1);
    // Not numbers.
    CHECK(!compare_decimal("nan", "1"));
    CHECK(!compare_decimal("1", "0x1p3"));
    CHECK(!compare_decimal("1e", "1"));
    // Exponents beyond 10^15 count as 10^15 (documented: far beyond any type's range).
    CHECK(compare_decimal("1e99999999999999999999", "1e99999999999999999998") == 0);
    CHECK(compare_decimal("1e999999999999999", "1e1000000000000000") == -1);
}

TEST_CASE("decimal: the sign and the exponent order numbers before the digits", "[decimal]") {
    using levels::compare;
    // Each pair's order follows from the written values alone.
    CHECK(compare(d("-1e-300"), d("0")) == -1);
    CHECK(compare(d("0"), d("-0.0")) == 0);
    CHECK(compare(d("-12.5"), d("-12.49")) == -1);
    CHECK(compare(d("1.2e+3"), d("1199.9999")) == 1);
    // Exponents beyond 10^15 are capped, and a difference that would span them is refused.
    CHECK(d("1e99999999999999999999").exponent == 1000000000000000);
    CHECK(d("123.45e-2").exponent == 0);
    CHECK_THROWS_AS(levels::subtract(d("1e2000000"), d("1")), std::invalid_argument);
}
