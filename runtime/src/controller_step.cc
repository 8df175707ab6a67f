// The real-time part of adrc_runtime::Controller: Reset() and Step(). Kept in its own
// translation unit so that its code size can be measured alone (bench/runtime_controller_bench.cc).
//
// The model, the observers, fal, the fuzzy scheduler and the feedback linearization are the
// shared kernels of this library's headers (nominal_model.h, adrc_law.h, torque_law.h), which
// the workbench runs too: this file only wires them to the Controller's state and output.

#include <cstddef>
#include <limits>

#include "adrc_runtime/adrc_law.h"
#include "adrc_runtime/controller.h"
#include "adrc_runtime/nominal_model.h"
#include "adrc_runtime/torque_law.h"

namespace adrc_runtime {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

void Controller::Prepare(const Measurement& m, Point* pt) const noexcept {
  const double* q = m.q.data();
  const double* v = m.v.data();
  PrepareLinearizationPoint(model_, constants_, q, v, ComputeTrigWithFastSinCos<double>(q), pt);
}

void Controller::Reset(const Measurement& first) noexcept {
  reset_ = true;
  for (double& u : last_u_applied_) u = 0.0;
  if (status_ != Status::kOk) return;
  constants_ = ReducedDynamicsConstants<double>(model_);  // Configure() always precedes Reset()
  Point pt;
  Prepare(first, &pt);
  for (int i = 0; i < 4; ++i) {
    Channel& c = channels_[static_cast<std::size_t>(i)];
    c.z[0] = pt.task_position[i];
    c.z[1] = pt.task_velocity[i];
    c.z[2] = 0.0;
  }
}

void Controller::Step(const Measurement& measured, const Reference& ref, Output* out) noexcept {
  if (status_ != Status::kOk) {
    *out = Output{};
    for (auto& z : out->eso) z = {kNaN, kNaN, kNaN};
    out->b1 = out->b2 = {kNaN, kNaN, kNaN, kNaN};
    return;
  }
  if (!reset_) Reset(measured);
  Point pt;
  Prepare(measured, &pt);
  Vector4Of<double> u;
  const ControllerKind kind = gains_.kind;
  if (kind == ControllerKind::kCtcPd) {
    for (int i = 0; i < 4; ++i) {
      const Channel& c = channels_[static_cast<std::size_t>(i)];
      const std::size_t k = static_cast<std::size_t>(i);
      u[i] = CtcPdLaw(c.b1, c.b2, ref.position[k], ref.velocity[k], ref.acceleration[k],
                      pt.task_position[i], pt.task_velocity[i]);
      out->eso[k] = {kNaN, kNaN, kNaN};
      out->b1[k] = c.b1;
      out->b2[k] = c.b2;
    }
  } else if (kind == ControllerKind::kLadrc) {
    for (int i = 0; i < 4; ++i) {
      Channel& c = channels_[static_cast<std::size_t>(i)];
      const std::size_t k = static_cast<std::size_t>(i);
      UpdateEsoState(c.eso, pt.task_position[i], pt.task_velocity[i], last_u_applied_[i], c.z);
      out->eso[k] = {c.z[0], c.z[1], c.z[2]};
      u[i] = LadrcLaw(c.b1, c.b2, c.eso.b0, ref.position[k], ref.velocity[k], ref.acceleration[k],
                      c.z);
      out->b1[k] = kNaN;
      out->b2[k] = kNaN;
    }
  } else {
    const bool fuzzy = kind == ControllerKind::kFuzzyAdrc;
    const AdrcLawModeOf<double> mode{fuzzy, gains_.feedforward, fuzzy, gains_.feedforward};
    for (int i = 0; i < 4; ++i) {
      Channel& c = channels_[static_cast<std::size_t>(i)];
      const std::size_t k = static_cast<std::size_t>(i);
      // z, b1 and b2 in locals: written through pointers into c or *out, they would have to be
      // reread after every store.
      double z[3] = {c.z[0], c.z[1], c.z[2]};
      double b1, b2;
      u[i] = StepAdrcChannel<double>(c, mode, pt.task_position[i], pt.task_velocity[i],
                                     last_u_applied_[i], ref.position[k], ref.velocity[k],
                                     ref.acceleration[k], z, &b1, &b2);
      for (int j = 0; j < 3; ++j) c.z[j] = z[j];
      out->eso[k] = {z[0], z[1], z[2]};
      out->b1[k] = b1;
      out->b2[k] = b2;
    }
  }
  Vector4Of<double> torque, u_applied;
  out->saturated = LinearizationTorque<double>(gains_.linearization, pt, u, torque, u_applied);
  for (int i = 0; i < 4; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    out->torque[k] = torque[i];
    out->u[k] = u[i];
    if (kind != ControllerKind::kCtcPd) last_u_applied_[i] = u_applied[i];
  }
  out->sigma_min = pt.sigma_min;
}

}  // namespace adrc_runtime
