#include "src/model/model_parameters.h"

#include <cmath>
#include <sstream>

namespace adrc {

std::string ValidateModelParameters(const ModelParams& p) {
  auto positive = [](const char* name, double value) -> std::string {
    if (std::isfinite(value) && value > 0.0) return {};
    std::ostringstream os;
    os << name << " = " << value << ": must be a finite number > 0";
    return os.str();
  };
  auto non_negative = [](const std::string& name, double value) -> std::string {
    if (std::isfinite(value) && value >= 0.0) return {};
    std::ostringstream os;
    os << name << " = " << value << ": must be a finite number >= 0";
    return os.str();
  };
  const std::pair<const char*, double> strictly_positive[] = {
      {"m0", p.m0}, {"m1", p.m1}, {"m2", p.m2}, {"l2", p.l2}, {"J0", p.J0},
      {"J1", p.J1}, {"J2", p.J2}, {"r", p.r},   {"b", p.b},   {"d", p.d}};
  for (const auto& [name, value] : strictly_positive) {
    if (auto err = positive(name, value); !err.empty()) return err;
  }
  if (auto err = non_negative("l1", p.l1); !err.empty()) return err;
  if (auto err = non_negative("g", p.g); !err.empty()) return err;
  for (int i = 0; i < 4; ++i) {
    if (auto err = non_negative(std::string(kModelParameterNames[12 + i]), p.viscous[i]);
        !err.empty())
      return err;
  }
  return {};
}

}  // namespace adrc
