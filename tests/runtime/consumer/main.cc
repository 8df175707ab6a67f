// A minimal robot program using the runtime controller (built by
// tests/runtime/consumer_test.cmake): configure with the default gains and nominal model, start
// at a measured state, run one control period towards a reference 5 cm ahead, and check that
// the torque is finite and not all zero. Prints the torque; exit code 0 on success.
#include <cmath>
#include <cstdio>

#include "adrc_runtime/controller.h"

int main() {
  adrc_runtime::Controller controller;
  const adrc_runtime::Status status =
      controller.Configure(adrc_runtime::Gains{}, adrc_runtime::ModelParams{});
  if (status != adrc_runtime::Status::kOk) {
    std::printf("Configure failed: %s\n", adrc_runtime::StatusMessage(status));
    return 1;
  }
  adrc_runtime::Measurement m;
  m.q = {0.0, 0.0, 0.0, 0.3, 0.7};  // [x_c, y_c, φ, θ1, θ2]
  controller.Reset(m);
  adrc_runtime::Reference r;
  for (double& x : r.position) x = 0.05;  // 5 cm off in every task coordinate
  adrc_runtime::Output out;
  controller.Step(m, r, &out);
  bool any_nonzero = false;
  std::printf("torque [N*m]:");
  for (const double t : out.torque) {
    std::printf(" %.6g", t);
    if (!std::isfinite(t)) return 1;
    any_nonzero = any_nonzero || t != 0.0;
  }
  std::printf("\n");
  return any_nonzero ? 0 : 1;
}
