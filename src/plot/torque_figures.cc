#include "src/plot/torque_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "src/plot/csv_columns.h"

namespace adrc {

namespace {

constexpr const char* kActuators[4] = {"l", "r", "1", "2"};
constexpr const char* kPanelTitles[4] = {"left wheel τ_l", "right wheel τ_r", "joint 1 τ_1",
                                         "joint 2 τ_2"};

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

bool HasAll(const std::vector<std::string>& header, const std::string& prefix) {
  return std::all_of(std::begin(kActuators), std::end(kActuators), [&](const char* a) {
    return std::find(header.begin(), header.end(), prefix + a) != header.end();
  });
}

// The saturation marks of actuator `a` on `value` (a column name); none when neither flags nor
// a finite limit tell.
void AddSaturationMarks(const std::string& csv, const std::string& a, const std::string& value,
                        bool flags, double limit, std::vector<LineSpec>* lines) {
  const std::string v = "column('" + value + "')";
  std::string expr;
  std::string column = value;
  if (flags) {
    column = "sat_" + a;
    expr = "column('" + column + "') > 0.5 ? " + v + " : NaN";
  } else if (std::isfinite(limit)) {
    expr = "abs(" + v + ") >= " + Num(limit * (1 - 1e-9)) + " ? " + v + " : NaN";
  } else {
    return;
  }
  lines->push_back({"saturated", csv, "t", column, 1.0, 1.0, "points lt 2 pt 7 ps 0.5", expr});
}

PanelSpec ActuatorPanel(const std::string& csv, const TorqueColumns& c, int i, double limit) {
  const std::string a = kActuators[i];
  PanelSpec p;
  p.title = kPanelTitles[i] + (std::isfinite(limit) ? " (limit ±" + Num(limit) + " N·m)" : "");
  p.y_label = "torque [N·m]";
  const std::string demanded = "tau_" + a;
  const std::string applied = c.applied ? "tau_applied_" + a : demanded;
  if (c.applied) {
    p.lines.push_back({"applied", csv, "t", applied, 1.0, 1.0, "lines lt 1 lw 2.5"});
    p.lines.push_back({"demanded", csv, "t", demanded, 1.0, 1.0, "lines lt 7 lw 1 dt (5,3)"});
  } else {
    p.lines.push_back({"torque", csv, "t", demanded, 1.0, 1.0, "lines lt 1 lw 1.5"});
  }
  if (std::isfinite(limit)) {
    const std::string style = "lines lt 7 lw 1.2 dt (10,6)";
    p.lines.push_back({"limit ±τ_max", csv, "t", "t", 1.0, 1.0, style, Num(limit)});
    p.lines.push_back({"", csv, "t", "t", 1.0, 1.0, style, Num(-limit)});
  }
  AddSaturationMarks(csv, a, applied, c.saturation_flags, limit, &p.lines);
  return p;
}

}  // namespace

TorqueColumns TorqueColumnsOf(const std::string& trace_csv) {
  const std::vector<std::string> header = ReadCsvHeader(trace_csv);
  return {HasAll(header, "tau_applied_"), HasAll(header, "sat_")};
}

FigureFiles PlotTorques(const std::string& trace_csv, const TorqueColumns& columns,
                        const std::array<double, 4>& limits, const std::string& out_stem,
                        const std::string& title, int max_points_per_line) {
  std::vector<PanelSpec> panels;
  for (int i = 0; i < 4; ++i) panels.push_back(ActuatorPanel(trace_csv, columns, i, limits[i]));
  FigureOptions o;
  o.title = title;
  o.x_label = "t [s]";
  o.height = 800;
  o.max_points_per_line = max_points_per_line;
  return PlotPanels(panels, 2, 2, o, out_stem);
}

}  // namespace adrc
