// The numbers of the report tools: exact decimals (format/decimal.hpp) where printed digits are
// compared, and Number where the report computes besides them.
#pragma once

#include "format/decimal.hpp"

namespace report {

// What the report computes with besides exact digits: orders, error moduli down to 1e-4900 and
// their ratios, bounds. Never an input to an extrapolation.
using Number = long double;

// The report's code names the exact decimals without their namespace.
using levels::absolute;
using levels::compare_magnitude;
using levels::compare_printed;
using levels::Decimal;
using levels::decimal_or_throw;
using levels::DigitAgreement;
using levels::parse_decimal;
using levels::round_digits;
using levels::same_value;
using levels::scientific_rounded;
using levels::scientific_truncated;
using levels::subtract;
using levels::to_long_double;
using levels::truncate_digits;
using levels::upper_exponent;

}  // namespace report
