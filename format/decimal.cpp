#include "format/decimal.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "format/real_text.hpp"

namespace levels {

namespace {

constexpr long exponent_cap = 1000000000000000;  // 10^15
// The widest exact difference subtract() writes out, in decades.
constexpr long widest_difference = 1000000;

}  // namespace

std::optional<Decimal> parse_decimal(std::string_view text) {
    if (!scan_number(text).valid) return std::nullopt;
    Decimal d;
    std::size_t i = 0;
    if (text[i] == '+' || text[i] == '-') d.negative = (text[i++] == '-');
    std::string mantissa;  // every mantissa digit, without the point
    long point = -1;       // mantissa digits before the point
    for (; i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.'); ++i) {
        if (text[i] == '.') point = static_cast<long>(mantissa.size());
        else mantissa += text[i];
    }
    if (point < 0) point = static_cast<long>(mantissa.size());
    long exponent10 = 0;
    if (i < text.size()) {
        ++i;  // the 'e'
        bool exponent_negative = false;
        if (text[i] == '+' || text[i] == '-') exponent_negative = text[i++] == '-';
        for (; i < text.size(); ++i)
            if (exponent10 < exponent_cap) exponent10 = exponent10 * 10 + (text[i] - '0');
        if (exponent10 > exponent_cap) exponent10 = exponent_cap;
        if (exponent_negative) exponent10 = -exponent10;
    }
    const std::size_t first = mantissa.find_first_not_of('0');
    if (first == std::string::npos) return Decimal{};  // zero, without a sign
    d.zero = false;
    d.digits = mantissa.substr(first);
    // the digit at mantissa index k stands for 10^(point - 1 - k)
    d.exponent = point - 1 - static_cast<long>(first) + exponent10;
    return d;
}

Decimal decimal_or_throw(std::string_view text, const std::string& what) {
    const auto d = parse_decimal(text);
    if (!d) throw std::invalid_argument("'" + std::string(text) + "' is not a number (" + what + ")");
    return *d;
}

Decimal truncate_digits(const Decimal& d, std::size_t n) {
    Decimal t = d;
    if (d.zero) return t;
    t.digits = d.digits.substr(0, n);
    while (t.digits.size() < n) t.digits += '0';
    return t;
}

Decimal round_digits(const Decimal& d, std::size_t n) {
    Decimal r = truncate_digits(d, n);
    if (d.zero || n == 0) return r;
    // Half up on the exact digits: the first dropped digit decides.
    if (d.digits.size() > n && d.digits[n] >= '5') {
        std::size_t k = n;
        while (k > 0) {
            --k;
            if (r.digits[k] == '9') {
                r.digits[k] = '0';
            } else {
                ++r.digits[k];
                return r;
            }
        }
        r.digits = "1" + r.digits.substr(0, n - 1);  // 9.99 -> 10.0 = 1.00 one decade up
        ++r.exponent;
    }
    return r;
}

namespace {

std::string without_trailing_zeros(const std::string& digits) {
    const std::size_t last = digits.find_last_not_of('0');
    return last == std::string::npos ? std::string() : digits.substr(0, last + 1);
}

// |d| as an integer digit string scaled so that its last digit stands for 10^low.
std::string scaled(const Decimal& d, long low) {
    const long last = d.exponent - static_cast<long>(d.digits.size()) + 1;
    return d.digits + std::string(static_cast<std::size_t>(last - low), '0');
}

int compare_integers(const std::string& a, const std::string& b) {  // same length, digits only
    return a < b ? -1 : (a > b ? 1 : 0);
}

}  // namespace

bool same_value(const Decimal& a, const Decimal& b) {
    if (a.zero || b.zero) return a.zero && b.zero;
    return a.negative == b.negative && a.exponent == b.exponent &&
           without_trailing_zeros(a.digits) == without_trailing_zeros(b.digits);
}

Decimal absolute(const Decimal& d) {
    Decimal a = d;
    a.negative = false;
    return a;
}

int compare_magnitude(const Decimal& a, const Decimal& b) {
    if (a.zero || b.zero) return a.zero && b.zero ? 0 : (a.zero ? -1 : 1);
    if (a.exponent != b.exponent) return a.exponent < b.exponent ? -1 : 1;
    std::string x = a.digits, y = b.digits;
    const std::size_t n = std::max(x.size(), y.size());
    x.resize(n, '0');
    y.resize(n, '0');
    return compare_integers(x, y);
}

int compare(const Decimal& a, const Decimal& b) {
    const int sign_a = a.zero ? 0 : (a.negative ? -1 : 1), sign_b = b.zero ? 0 : (b.negative ? -1 : 1);
    if (sign_a != sign_b) return sign_a < sign_b ? -1 : 1;
    const int magnitude = compare_magnitude(a, b);
    return sign_a >= 0 ? magnitude : -magnitude;
}

std::optional<int> compare_decimal(std::string_view a, std::string_view b) {
    const auto x = parse_decimal(a);
    if (!x) return std::nullopt;
    const auto y = parse_decimal(b);
    if (!y) return std::nullopt;
    return compare(*x, *y);
}

Decimal subtract(const Decimal& a, const Decimal& b) {
    if (b.zero) return a;
    if (a.zero) {
        Decimal r = b;
        r.negative = !b.negative;
        return r;
    }
    const long low = std::min(a.exponent - static_cast<long>(a.digits.size()) + 1,
                              b.exponent - static_cast<long>(b.digits.size()) + 1);
    if (std::max(a.exponent, b.exponent) - low > widest_difference)
        throw std::invalid_argument("the exact difference of two decimals " + std::to_string(widest_difference) +
                                    " decades apart is too long to write");
    std::string x = scaled(a, low), y = scaled(b, low);
    const std::size_t n = std::max(x.size(), y.size());
    x.insert(0, n - x.size(), '0');
    y.insert(0, n - y.size(), '0');
    // a - b = sa |a| - sb |b|: add magnitudes when the signs differ, else subtract the smaller.
    std::string result(n + 1, '0');
    bool negative = false;
    if (a.negative != b.negative) {
        int carry = 0;
        for (std::size_t k = n; k-- > 0;) {
            const int s = (x[k] - '0') + (y[k] - '0') + carry;
            result[k + 1] = static_cast<char>('0' + s % 10);
            carry = s / 10;
        }
        result[0] = static_cast<char>('0' + carry);
        negative = a.negative;
    } else {
        const int order = compare_integers(x, y);
        if (order == 0) return Decimal{};
        const std::string& big = order > 0 ? x : y;
        const std::string& small = order > 0 ? y : x;
        int borrow = 0;
        for (std::size_t k = n; k-- > 0;) {
            int s = (big[k] - '0') - (small[k] - '0') - borrow;
            borrow = s < 0;
            if (s < 0) s += 10;
            result[k + 1] = static_cast<char>('0' + s);
        }
        // |a| > |b| keeps a's sign; |a| < |b| gives the opposite of b's
        negative = order > 0 ? a.negative : !b.negative;
    }
    const std::size_t first = result.find_first_not_of('0');
    if (first == std::string::npos) return Decimal{};
    Decimal r;
    r.zero = false;
    r.negative = negative;
    r.digits = without_trailing_zeros(result.substr(first));
    // result's last digit stands for 10^low; its digit at index k for 10^(low + size - 1 - k)
    r.exponent = low + static_cast<long>(result.size() - 1 - first);
    return r;
}

long double to_long_double(const Decimal& d) {
    if (d.zero) return 0.0L;
    const std::string digits = d.digits.substr(0, 30);
    const std::string text = std::string(d.negative ? "-" : "") + digits.substr(0, 1) + "." +
                             (digits.size() > 1 ? digits.substr(1) : "0") + "e" + std::to_string(d.exponent);
    return std::strtold(text.c_str(), nullptr);
}

DigitAgreement compare_printed(const Decimal& printed, const Decimal& precise) {
    DigitAgreement agreement;
    agreement.printed = printed.zero ? 1 : static_cast<int>(printed.digits.size());
    if (printed.zero || precise.zero) {
        const bool both = printed.zero && precise.zero;
        agreement.common = both ? agreement.printed : 0;
        agreement.truncated = agreement.rounded = both;
        return agreement;
    }
    const std::size_t n = printed.digits.size();
    if (printed.negative == precise.negative && printed.exponent == precise.exponent) {
        const Decimal longer = truncate_digits(precise, n);
        int common = 0;
        while (common < agreement.printed && printed.digits[common] == longer.digits[common]) ++common;
        agreement.common = common;
    }
    const auto equal = [&](const Decimal& x) {
        return x.negative == printed.negative && x.exponent == printed.exponent && x.digits == printed.digits;
    };
    agreement.truncated = equal(truncate_digits(precise, n));
    agreement.rounded = equal(round_digits(precise, n));
    return agreement;
}

namespace {

std::string scientific(const Decimal& t, std::size_t n, char exponent_letter) {
    if (t.zero) return "0";
    std::string text = t.negative ? "-" : "";
    text += t.digits.substr(0, 1);
    if (n > 1) text += "." + t.digits.substr(1, n - 1);
    text += exponent_letter;
    text += t.exponent < 0 ? '-' : '+';
    const long magnitude = t.exponent < 0 ? -t.exponent : t.exponent;
    if (magnitude < 10) text += "0";
    return text + std::to_string(magnitude);
}

}  // namespace

std::string scientific_truncated(const Decimal& d, std::size_t n, char exponent_letter) {
    if (n == 0) n = 1;
    return scientific(truncate_digits(d, n), n, exponent_letter);
}

std::string scientific_rounded(const Decimal& d, std::size_t n, char exponent_letter) {
    if (n == 0) n = 1;
    return scientific(round_digits(d, n), n, exponent_letter);
}

std::string upper_exponent(const std::string& number) {
    std::string text = number;
    std::replace(text.begin(), text.end(), 'e', 'E');
    return text;
}

}  // namespace levels
