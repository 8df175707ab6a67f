#include "src/control/runtime_controller_adapter.h"

#include <cstddef>
#include <stdexcept>

#include "src/control/gain_field_table.h"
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

// ControllerConfig holds the runtime's gain structs (controller_gains.h), only arranged
// differently (the ADRC sections under .adrc): the same members, nothing else.
static_assert(sizeof(ControllerConfig) == sizeof(adrc_runtime::Gains));
// Every numeric member of the runtime's gains is a row of the gain table (the per-struct checks
// are in adrc_runtime/gain_fields.h): besides the rows only kind, feedforward and the two rule
// tables, with the padding of this (LP64) layout after kind and feedforward.
static_assert(sizeof(adrc_runtime::Gains) ==
              sizeof(double) *
                      (2 + adrc_runtime::GainSectionDoubles(GainSection::kTop) +
                       adrc_runtime::GainSectionDoubles(GainSection::kLinearization) +
                       kChannels * (adrc_runtime::GainSectionDoubles(GainSection::kEso) +
                                    adrc_runtime::GainSectionDoubles(GainSection::kFeedback) +
                                    adrc_runtime::GainSectionDoubles(GainSection::kFuzzy) +
                                    adrc_runtime::GainSectionDoubles(GainSection::kLadrc) +
                                    adrc_runtime::GainSectionDoubles(GainSection::kCtcPd))) +
                  2 * sizeof(adrc_runtime::RuleTable));

adrc_runtime::Gains ToRuntimeGains(const ControllerConfig& c) {
  adrc_runtime::Gains g;
  g.kind = c.kind;
  g.feedforward = c.feedforward;
  adrc_runtime::CopyGainFields(GainRefsOf(c), adrc_runtime::GainRefsOf(g));  // every table row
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
