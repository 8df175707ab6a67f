#include "src/control/runtime_controller_adapter.h"

#include <cstddef>
#include <stdexcept>

#include "src/model/model_parameter_table.h"

namespace adrc {

namespace {

adrc_runtime::Measurement ToMeasurement(const ControllerInput& in) {
  adrc_runtime::Measurement m;
  for (int i = 0; i < 5; ++i) m.q[static_cast<std::size_t>(i)] = in.q[i];
  for (int i = 0; i < 4; ++i) m.v[static_cast<std::size_t>(i)] = in.v[i];
  return m;
}

}  // namespace

adrc_runtime::Gains ToRuntimeGains(const ControllerConfig& c) {
  adrc_runtime::Gains g;
  g.kind = static_cast<adrc_runtime::ControllerKind>(static_cast<int>(c.kind));
  g.sample_time = c.sample_time;
  g.feedforward = c.feedforward;
  g.linearization.dls_threshold = c.linearization.dls_threshold;
  g.linearization.dls_max_damping = c.linearization.dls_max_damping;
  g.linearization.torque_limit = c.linearization.torque_limit;
  for (std::size_t i = 0; i < 4; ++i) {
    const EsoGains& e = c.adrc.eso[i];
    g.eso[i] = {e.gamma1, e.gamma2, e.gamma3, e.eta1, e.eta2};
    const NonlinearFeedbackGains& f = c.adrc.feedback[i];
    g.feedback[i] = {f.b1, f.b2, f.theta1, f.delta1, f.theta2, f.delta2};
    const FuzzyChannelParams& z = c.adrc.fuzzy[i];
    g.fuzzy[i] = {z.ke, z.kec, z.kb1, z.kb2, z.input_shape, z.output_shape};
    g.ladrc[i] = {c.ladrc[i].omega_o, c.ladrc[i].omega_c, c.ladrc[i].b0};
    g.ctc_pd[i] = {c.ctc_pd[i].kp, c.ctc_pd[i].kd};
  }
  g.rules_delta_b1 = c.adrc.rules.delta_b1;
  g.rules_delta_b2 = c.adrc.rules.delta_b2;
  return g;
}

// Every member of the runtime's model is a row of the table (no member left at its default).
static_assert(sizeof(adrc_runtime::ModelParams) == kNumModelParameters * sizeof(double));

adrc_runtime::ModelParams ToRuntimeModel(const ModelParams& p) {
  adrc_runtime::ModelParams m;
  CopyModelParameters(p,
                      &m);  // the runtime's struct has the same members (model_parameter_table.h)
  return m;
}

RuntimeControllerAdapter::RuntimeControllerAdapter(const ControllerConfig& config,
                                                   const ModelParams& nominal)
    : kind_(config.kind) {
  const adrc_runtime::Status s =
      runtime_.Configure(ToRuntimeGains(config), ToRuntimeModel(nominal));
  if (s != adrc_runtime::Status::kOk) {
    throw std::invalid_argument(std::string("runtime controller refused the configuration: ") +
                                adrc_runtime::StatusMessage(s));
  }
}

void RuntimeControllerAdapter::Reset(const ControllerInput& first) {
  runtime_.Reset(ToMeasurement(first));
}

void RuntimeControllerAdapter::Compute(const ControllerInput& in, ControllerOutput* out) {
  adrc_runtime::Reference ref;
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ref.position[k] = in.reference.position[i];
    ref.velocity[k] = in.reference.velocity[i];
    ref.acceleration[k] = in.reference.acceleration[i];
  }
  adrc_runtime::Output o;
  runtime_.Step(ToMeasurement(in), ref, &o);
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out->torque[i] = o.torque[k];
    out->u[i] = o.u[k];
    out->b1[i] = o.b1[k];
    out->b2[i] = o.b2[k];
    for (int j = 0; j < 3; ++j) out->eso_state(i, j) = o.eso[k][static_cast<std::size_t>(j)];
  }
  out->jacobian_sigma_min = o.sigma_min;
  out->saturated = o.saturated;
}

}  // namespace adrc
