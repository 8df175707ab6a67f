#include "src/io/identification_figure.h"

#include <exception>
#include <filesystem>
#include <sstream>
#include <vector>

#include "optim/identification/identification_options.h"
#include "src/common/atomic_file.h"
#include "src/plot/gnuplot_figures.h"

namespace adrc {

namespace {

constexpr const char* kTorqueNames[4] = {"tau_l", "tau_r", "tau_1", "tau_2"};

// Measured (solid) and model (dashed) line of each torque; the pitch torque (gravity-loaded,
// several N m) on the right axis.
std::vector<LineSpec> TorqueLines(const std::string& data) {
  std::vector<LineSpec> lines;
  for (int i = 0; i < 4; ++i) {
    const std::string axes = i == 3 ? " axes x1y2" : "";
    const std::string label = std::string(kTorqueNames[i]) + (i == 3 ? " (right axis)" : "");
    lines.push_back({label + " measured", data, "t", kTorqueNames[i], 1.0, 1.0,
                     "lines lt " + std::to_string(i + 1) + " lw 1.5" + axes});
    lines.push_back({label + " model", data, "t", std::string("model_") + kTorqueNames[i], 1.0, 1.0,
                     "lines lt " + std::to_string(i + 1) + " dt 2 lw 1.5" + axes});
  }
  return lines;
}

}  // namespace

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

TorqueFigure WriteTorqueFigure(const std::string& dir, const IdentificationResult& r) {
  const std::filesystem::path fig = std::filesystem::path(dir) / "figures";
  std::filesystem::create_directories(fig);
  const std::string data = (fig / "torques.csv").string();
  WriteFileAtomically(data, TorqueComparisonCsv(r));
  FigureOptions fo;
  fo.title = "Measured vs model-predicted torques (" +
             std::string(IdentificationMethodName(r.method)) +
             ", filtered with the differentiator kernel)";
  fo.x_label = "t [s]";
  fo.y_label = "wheel and turret torque [N m]";
  fo.extra_settings = "set ytics nomirror\nset y2tics\nset y2label 'pitch torque tau_2 [N m]'";
  TorqueFigure out;
  try {
    out.png = PlotLines(TorqueLines(data), fo, (fig / "torques").string()).png;
  } catch (const std::exception& e) {
    out.warning = e.what();
  }
  return out;
}

}  // namespace adrc
