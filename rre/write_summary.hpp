// The one-line results of --best, --gci and --lsq (docs/levels-format.md "One line per variable"):
// "T = 1.648721270700 ± 8.5e-15 (Np = 1024, m = 2, p = 5.99, ok)". The uncertainty gets two
// significant digits and the value its digits down to the uncertainty's second digit: the digits
// beyond it are not backed by the data.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

#include "run_common.hpp"

namespace rre::program {

// A number written in scientific notation ("d.ddde±XX") in the form people read: fixed notation
// for decimal exponents from -4 to 5 ("0.0012", "1.6487"), else scientific with a short exponent
// ("8.5e-15"). The digits are kept as they are: none is added or dropped.
inline std::string readable(const std::string& scientific) {
    const std::size_t e = scientific.find_first_of("eE");
    if (e == std::string::npos) return scientific;
    std::string mantissa = scientific.substr(0, e);
    const long exponent = std::strtol(scientific.c_str() + e + 1, nullptr, 10);
    std::string sign;
    if (!mantissa.empty() && (mantissa[0] == '-' || mantissa[0] == '+')) {
        if (mantissa[0] == '-') sign = "-";
        mantissa.erase(0, 1);
    }
    std::string digits;
    for (const char c : mantissa)
        if (c != '.') digits += c;
    if (exponent < -4 || exponent > 5) {
        const std::string rest = digits.size() > 1 ? "." + digits.substr(1) : "";
        return sign + digits.substr(0, 1) + rest + "e" + (exponent < 0 ? "-" : "") + std::to_string(std::labs(exponent));
    }
    if (exponent < 0) return sign + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
    const std::size_t point = static_cast<std::size_t>(exponent) + 1;
    if (digits.size() <= point) return sign + digits + std::string(point - digits.size(), '0');
    return sign + digits.substr(0, point) + "." + digits.substr(point);
}

// Decimal exponent of a non-zero value: floor(log10 |x|), from its scientific text (exact, where
// log10 in floating point can be off by one at a power of ten).
template <class Real>
long decimal_exponent(const Real& value) {
    const std::string text = levels::format_real(value);
    return std::strtol(text.c_str() + text.find_first_of("eE") + 1, nullptr, 10);
}

// "value ± U" with U to two significant digits and the value to U's second digit, at most the
// working type's round-trip digits (or --digits).
template <class Real>
std::string value_with_uncertainty(const Real& value, const Real& uncertainty, int digits_cap) {
    using std::abs;
    const int cap = digits_cap > 0 ? digits_cap : levels::round_trip_digits<Real>();
    if (!(uncertainty > 0)) return readable(format_digits(value, cap)) + " ± 0";
    const long u_exponent = decimal_exponent(uncertainty);
    int value_digits = 2;
    if (value != 0) value_digits = static_cast<int>(decimal_exponent(value) - u_exponent + 2);
    value_digits = std::max(1, std::min(value_digits, cap));
    return readable(format_digits(value, value_digits)) + " ± " + readable(format_digits(uncertainty, std::min(2, cap)));
}

// A short number for the parentheses (an order, a ratio): three significant digits.
template <class Real>
std::string short_number(const std::optional<Real>& value) {
    if (!value) return "NA";
    return readable(format_digits(*value == 0 ? Real(0) : *value, 3));
}

}  // namespace rre::program
