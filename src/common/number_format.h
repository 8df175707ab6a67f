#pragma once
// The one number formatter: the shortest decimal text that reads back as exactly the same
// double (std::to_chars without a precision), for messages, CSV files and exports.
//   FormatNumber(22.0) == "22", FormatNumber(0.1) == "0.1", FormatNumber(1e-7) == "1e-07",
//   FormatNumber(NaN) == "nan", FormatNumber(-inf) == "-inf".
// FormatNumberWithPoint keeps a decimal point or an exponent mantissa point ("100.0",
// "1.0e-05"), for formats where "100" would read as an integer (YAML, C++).

#include <string>

namespace adrc {

/// Appends FormatNumber(x) to *out (no allocation beyond the string's growth).
void AppendNumber(std::string* out, double x);
/// The shortest text that reads back as exactly `x`; "nan", "inf", "-inf" otherwise.
std::string FormatNumber(double x);
/// As FormatNumber, but always with a '.' in the mantissa ("100.0", "1.0e-05", "inf", "nan").
std::string FormatNumberWithPoint(double x);

}  // namespace adrc
