#include "src/plot/identification_figures.h"

#include <vector>

namespace adrc {

namespace {

constexpr const char* kTorqueNames[4] = {"tau_l", "tau_r", "tau_1", "tau_2"};

// Measured (solid) and model (dashed) line of each torque; tau_2 on the right axis.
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

FigureFiles PlotTorqueComparison(const std::string& data_csv, const std::string& out_stem,
                                 const std::string& method) {
  FigureOptions fo;
  fo.title = "Measured vs model-predicted torques (" + method +
             ", filtered with the differentiator kernel)";
  fo.x_label = "t [s]";
  fo.y_label = "wheel and turret torque [N m]";
  fo.extra_settings = "set ytics nomirror\nset y2tics\nset y2label 'pitch torque tau_2 [N m]'";
  return PlotLines(TorqueLines(data_csv), fo, out_stem);
}

}  // namespace adrc
