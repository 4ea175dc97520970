// Exact decimals: numbers held as their decimal digits, which no floating type rounds. The one
// parser and printer of decimal text for every part of the project:
//   - the levels reader checks a column's order before the working type is known (compare_decimal),
//   - the precision choice tells whether a type gave a value back unchanged,
//   - the solver checks --dt, --smoothing-ratio and --jitter exactly,
//   - the report compares the paper's printed numbers (3 to 36 significant digits) with ours (36,
//     binary128) and the exact-arithmetic reference (100): differences are exact (subtract), so
//     1e-33 is told apart in two numbers near 1.6 without Boost.Multiprecision.
// A number is a sign, its significant digits and the decimal exponent of the first one.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace levels {

struct Decimal {
    bool negative = false;
    bool zero = true;     // every mantissa digit is 0
    std::string digits;   // significant digits, the first non-zero, trailing zeros kept ("130")
    long exponent = 0;    // the first digit stands for 10^exponent: 1.30E-11 has exponent -11
};

// The syntax of levels::scan_number ([+-] digits [. digits] [(e|E) [+-] digits]), whole token
// only. nullopt for anything else, "NA", "nan" and "inf" included. Exponents are exact up to
// +-10^15, far beyond any floating type; larger ones count as +-10^15.
std::optional<Decimal> parse_decimal(std::string_view text);
// The same, throwing std::invalid_argument("'TEXT' is not a number (what)") on failure.
Decimal decimal_or_throw(std::string_view text, const std::string& what);

// -1, 0 or 1 as a < b, a == b, a > b ("1.500e+00" == "1.5", "-0" == "0"), and the same for two
// tokens, nullopt if either is not a number.
int compare(const Decimal& a, const Decimal& b);
std::optional<int> compare_decimal(std::string_view a, std::string_view b);
// -1, 0, 1 as |a| < |b|, ==, >.
int compare_magnitude(const Decimal& a, const Decimal& b);
// Same sign, exponent and digits (after dropping trailing zeros): the same number.
bool same_value(const Decimal& a, const Decimal& b);

// The first n significant digits, cut (truncate) or rounded half up on the exact digits (round).
// Rounding may carry into a new leading digit (9.99 -> 10.0), which raises the exponent.
Decimal truncate_digits(const Decimal& d, std::size_t n);
Decimal round_digits(const Decimal& d, std::size_t n);

// a - b and |a|, exactly. subtract throws std::invalid_argument when the two exponents are more
// than a million decades apart (the exact difference would need that many digits).
Decimal subtract(const Decimal& a, const Decimal& b);
Decimal absolute(const Decimal& d);

// The nearest long double (through strtold on at most 30 digits): for ratios and bounds, never
// for digit comparisons.
long double to_long_double(const Decimal& d);

// How a printed number relates to a more precise value of the same quantity.
struct DigitAgreement {
    int printed = 0;         // significant digits printed
    int common = 0;          // leading significant digits shared (same sign and exponent needed)
    bool truncated = false;  // the printed digits are the precise value cut to `printed` digits
    bool rounded = false;    // ... or rounded half up to `printed` digits
};
DigitAgreement compare_printed(const Decimal& printed, const Decimal& precise);

// Scientific text with n significant digits, cut (truncated) or rounded: "1.30E-11" with
// exponent_letter 'E', at least two exponent digits; "0" for zero.
std::string scientific_truncated(const Decimal& d, std::size_t n, char exponent_letter = 'E');
std::string scientific_rounded(const Decimal& d, std::size_t n, char exponent_letter = 'E');

// The text of a number of the paper's style with every digit kept: "1.25e-01" -> "1.25E-01".
std::string upper_exponent(const std::string& number);

}  // namespace levels
