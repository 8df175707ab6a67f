#include "src/io/reports/trace_csv.h"

#include <charconv>
#include <cstdio>

#include "src/common/number_format.h"

namespace adrc {

const std::vector<std::string>& TraceColumnNames() {
  static const std::vector<std::string> names = [] {
    const char* ch[4] = {"xa", "ya", "xc", "yc"};
    std::vector<std::string> n = {"t",        "q_xc", "q_yc", "q_phi", "q_theta1",
                                  "q_theta2", "v_wl", "v_wr", "v_j1",  "v_j2"};
    for (const char* prefix : {"X_", "Xd_", "dXd_", "ddXd_", "e_"}) {
      for (const char* c : ch) n.push_back(std::string(prefix) + c);
    }
    for (const char* c : ch) {
      for (const char* z : {"z1_", "z2_", "z3_"}) n.push_back(std::string(z) + c);
    }
    for (const char* c : ch) n.push_back(std::string("u_") + c);
    for (const char* t : {"tau_l", "tau_r", "tau_1", "tau_2", "F_x", "F_y"}) n.push_back(t);
    for (const char* c : ch) {
      n.push_back(std::string("b1_") + c);
      n.push_back(std::string("b2_") + c);
    }
    n.push_back("sigma_min_J");
    n.push_back("saturated");
    // What the controller measured, what the drives applied and where they saturated.
    for (const char* q : {"qm_xc", "qm_yc", "qm_phi", "qm_theta1", "qm_theta2", "vm_wl", "vm_wr",
                          "vm_j1", "vm_j2", "tau_applied_l", "tau_applied_r", "tau_applied_1",
                          "tau_applied_2", "sat_l", "sat_r", "sat_1", "sat_2"})
      n.push_back(q);
    return n;
  }();
  return names;
}

CsvTraceWriter::CsvTraceWriter(std::ostream& out) : out_(out) {
  const auto& names = TraceColumnNames();
  for (std::size_t i = 0; i < names.size(); ++i) out_ << (i ? "," : "") << names[i];
  out_ << '\n';
  line_.reserve(4096);
}

namespace {

// One comma-separated field, the shortest text that round-trips.
void AppendField(std::string* line, double x) {
  if (!line->empty()) line->push_back(',');
  AppendNumber(line, x);
}

template <typename Vec>
void AppendAll(std::string* line, const Vec& v) {
  for (int i = 0; i < v.size(); ++i) AppendField(line, v[i]);
}

}  // namespace

void CsvTraceWriter::Append(const TraceRow& r) {
  line_.clear();
  AppendField(&line_, r.time);
  AppendAll(&line_, r.state.q);
  AppendAll(&line_, r.state.v);
  AppendAll(&line_, r.task);
  AppendAll(&line_, r.reference.position);
  AppendAll(&line_, r.reference.velocity);
  AppendAll(&line_, r.reference.acceleration);
  AppendAll(&line_, r.error);
  for (int i = 0; i < 4; ++i) AppendAll(&line_, r.control.eso_state.row(i));
  AppendAll(&line_, r.control.u);
  AppendAll(&line_, r.control.torque);
  AppendAll(&line_, r.disturbance);
  for (int i = 0; i < 4; ++i) {
    AppendField(&line_, r.control.b1[i]);
    AppendField(&line_, r.control.b2[i]);
  }
  AppendField(&line_, r.control.jacobian_sigma_min);
  line_ += r.control.saturated ? ",1" : ",0";
  AppendAll(&line_, r.measured.q);
  AppendAll(&line_, r.measured.v);
  AppendAll(&line_, r.applied_torque);
  for (bool s : r.saturated) line_ += s ? ",1" : ",0";
  line_.push_back('\n');
  out_ << line_;
}

FigureDataWriter::FigureDataWriter(std::ostream& out) : out_(out) {
  out_ << "t,X_xa,X_ya,X_xc,X_yc,Xd_xa,Xd_ya,Xd_xc,Xd_yc,e_xa,e_ya,e_xc,e_yc,"
          "dXd_xa,dXd_ya,dXd_xc,dXd_yc,q_phi\n";
}

void FigureDataWriter::Append(const TraceRow& r) {
  char buf[512];
  int n = std::snprintf(buf, sizeof(buf), "%.9g", r.time);
  for (const Eigen::Vector4d* v :
       {&r.task, &r.reference.position, &r.error, &r.reference.velocity}) {
    for (int i = 0; i < 4; ++i) n += std::snprintf(buf + n, sizeof(buf) - n, ",%.9g", (*v)[i]);
  }
  n += std::snprintf(buf + n, sizeof(buf) - n, ",%.9g", r.state.q[2]);
  buf[n++] = '\n';
  out_.write(buf, n);
}

}  // namespace adrc
