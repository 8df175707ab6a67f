#include "src/io/reports/identification_figure.h"

#include <filesystem>
#include <sstream>

#include "src/common/atomic_file.h"

namespace adrc {

std::string TorqueComparisonCsv(const IdentificationResult& r) {
  std::ostringstream csv;
  csv << "t,tau_l,tau_r,tau_1,tau_2,model_tau_l,model_tau_r,model_tau_1,model_tau_2\n";
  const auto& eq = r.equations.data.equations;
  csv.precision(10);
  for (std::size_t k = 0; k < eq.size(); ++k) {
    csv << eq[k].t;
    for (int i = 0; i < 4; ++i) csv << ',' << eq[k].tau[i];
    for (int i = 0; i < 4; ++i) csv << ',' << r.predicted_torque[k][i];
    csv << '\n';
  }
  return csv.str();
}

std::string WriteTorqueComparisonCsv(const std::string& dir, const IdentificationResult& r) {
  const std::filesystem::path fig = std::filesystem::path(dir) / "figures";
  std::filesystem::create_directories(fig);
  const std::string data = (fig / "torques.csv").string();
  WriteFileAtomically(data, TorqueComparisonCsv(r));
  return data;
}

}  // namespace adrc
