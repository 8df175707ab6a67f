#include "src/common/number_format.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace adrc {

void AppendNumber(std::string* out, double x) {
  if (std::isnan(x)) {  // one spelling for every NaN (to_chars writes "-nan" for some)
    out->append("nan");
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  out->append(buf, res.ptr);
}

std::string FormatNumber(double x) {
  std::string s;
  AppendNumber(&s, x);
  return s;
}

std::string FormatNumberWithPoint(double x) {
  std::string s = FormatNumber(x);
  if (s.find_first_of(".ni") != std::string::npos) return s;  // has '.', or inf / nan
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s + ".0";
  return s.substr(0, e) + ".0" + s.substr(e);
}

}  // namespace adrc
