#include "src/io/inputs/plant_hardware_json.h"

#include <algorithm>
#include <cmath>

#include "src/common/fnv1a.h"
#include "src/common/message_prefix.h"
#include "src/common/number_format.h"
#include "src/io/json/json_writing.h"

namespace adrc {

namespace {

using nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();

ActuatorConfig ReadActuators(JsonObjectReader obj) {
  ActuatorConfig a;
  obj.Read("torque_limit", &a.torque_limit, NumberRange::Positive(), ArrayForm::kScalarOrArray,
           kInf);
  obj.Read("rate_limit", &a.rate_limit, NumberRange::Positive(), ArrayForm::kScalarOrArray, kInf);
  obj.Read("lag", &a.lag, NumberRange::NonNegative(), ArrayForm::kScalarOrArray);
  obj.Read("known_to_controller", &a.known_to_controller);
  obj.Read("computation_delay", &a.computation_delay);
  obj.Finish();
  return a;
}

std::array<long long, 4> ReadCounts(const JsonNode& node) {
  std::array<long long, 4> counts{};
  if (node.value().is_number()) {
    counts.fill(node.Integer(0, kMaxEncoderCounts));
    return counts;
  }
  if (!node.value().is_array() || node.value().size() != 4)
    node.Fail(
        "must be a whole number or an array of 4 whole numbers (counts per revolution of "
        "[wheel l, wheel r, joint 1, joint 2], 0 = continuous)");
  for (std::size_t i = 0; i < 4; ++i) counts[i] = node.Element(i).Integer(0, kMaxEncoderCounts);
  return counts;
}

VelocitySource ReadVelocitySource(const JsonNode& node) {
  const std::string name = node.String();
  if (name == "measured") return VelocitySource::kMeasured;
  if (name == "encoder") return VelocitySource::kEncoder;
  node.Fail("unknown velocity source; allowed: \"measured\", \"encoder\"");
  return VelocitySource::kMeasured;
}

SensorConfig ReadSensors(JsonObjectReader obj) {
  SensorConfig s;
  {
    JsonObjectReader q = obj.Object("q");
    q.Read("noise", &s.q_noise, NumberRange::NonNegative(), ArrayForm::kScalarOrArray);
    q.Read("bias", &s.q_bias, NumberRange::Finite(), ArrayForm::kScalarOrArray);
    q.Finish();
  }
  {
    JsonObjectReader v = obj.Object("v");
    v.Read("noise", &s.v_noise, NumberRange::NonNegative(), ArrayForm::kScalarOrArray);
    v.Read("bias", &s.v_bias, NumberRange::Finite(), ArrayForm::kScalarOrArray);
    if (const auto node = v.Get("source")) s.velocity_source = ReadVelocitySource(*node);
    v.Finish();
  }
  if (const auto node = obj.Get("encoder_counts")) s.encoder_counts = ReadCounts(*node);
  obj.Read("sample_time", &s.sample_time, NumberRange::NonNegative());
  obj.Read("latency", &s.latency, NumberRange::NonNegative());
  obj.Finish();
  return s;
}

void Check(const std::string& error, const JsonObjectReader& obj) {
  if (!error.empty())
    throw InputError(MessagePrefix(obj.node().source()) + obj.path() + "." + error);
}

}  // namespace

PlantHardware ReadPlantHardware(JsonObjectReader& plant) {
  PlantHardware h;
  {
    JsonObjectReader actuators = plant.Object("actuators");
    h.actuators = ReadActuators(actuators);
    Check(h.actuators.Validate(), actuators);
  }
  {
    JsonObjectReader sensors = plant.Object("sensors");
    h.sensors = ReadSensors(sensors);
    Check(h.sensors.Validate(), sensors);
  }
  return h;
}

FailureCriteria ReadFailureCriteria(JsonObjectReader obj) {
  FailureCriteria f;
  auto read = [&](const char* key, double* out) {
    if (const auto node = obj.Get(key)) *out = node->NullableNumber(NumberRange::Positive(), kInf);
  };
  read("tracking_error", &f.tracking_error);
  read("saturation_time", &f.saturation_time);
  read("heading_change", &f.heading_change);
  obj.Finish();
  return f;
}

json ActuatorsToJson(const ActuatorConfig& a) {
  return {{"torque_limit", ScalarOrArray(a.torque_limit, InfAs::kNull)},
          {"rate_limit", ScalarOrArray(a.rate_limit, InfAs::kNull)},
          {"lag", ScalarOrArray(a.lag)},
          {"known_to_controller", a.known_to_controller},
          {"computation_delay", a.computation_delay}};
}

json SensorsToJson(const SensorConfig& s) {
  return {{"q", {{"noise", ScalarOrArray(s.q_noise)}, {"bias", ScalarOrArray(s.q_bias)}}},
          {"v",
           {{"noise", ScalarOrArray(s.v_noise)},
            {"bias", ScalarOrArray(s.v_bias)},
            {"source", VelocitySourceName(s.velocity_source)}}},
          {"encoder_counts", ScalarOrArray(s.encoder_counts)},
          {"sample_time", s.sample_time},
          {"latency", s.latency}};
}

json FailureCriteriaToJson(const FailureCriteria& f) {
  return {{"tracking_error", NumberOrNull(f.tracking_error)},
          {"saturation_time", NumberOrNull(f.saturation_time)},
          {"heading_change", NumberOrNull(f.heading_change)}};
}

namespace {

template <typename T>
std::string Joined(const std::array<T, 4>& a, double scale) {
  if (std::all_of(a.begin(), a.end(), [&](T x) { return x == a[0]; }))
    return FormatNumber(static_cast<double>(a[0]) * scale);
  std::string out;
  for (std::size_t i = 0; i < 4; ++i)
    out += (i ? "/" : "") + FormatNumber(static_cast<double>(a[i]) * scale);
  return out;
}

}  // namespace

std::string HardwareSummary(const PlantHardware& h) {
  const ActuatorConfig& a = h.actuators;
  const SensorConfig& s = h.sensors;
  if (a.ideal() && s.ideal()) return "ideal (no limits, perfect sensors)";
  const bool limited = std::any_of(a.torque_limit.begin(), a.torque_limit.end(),
                                   [](double x) { return std::isfinite(x); });
  std::string out = limited ? "torque limits " + Joined(a.torque_limit, 1.0) + " N·m"
                            : std::string("no torque limits");
  if (std::any_of(a.rate_limit.begin(), a.rate_limit.end(),
                  [](double r) { return std::isfinite(r); }))
    out += ", rate " + Joined(a.rate_limit, 1.0) + " N·m/s";
  if (std::any_of(a.lag.begin(), a.lag.end(), [](double x) { return x > 0; }))
    out += ", lag " + Joined(a.lag, 1e3) + " ms";
  if (a.computation_delay) out += ", computation delay";
  if (s.noisy()) out += ", sensor noise";
  if (std::any_of(s.encoder_counts.begin(), s.encoder_counts.end(),
                  [](long long c) { return c > 0; }))
    out += ", encoders " + Joined(s.encoder_counts, 1.0) + " counts/rev";
  out += std::string(", velocities ") + VelocitySourceName(s.velocity_source);
  if (s.latency > 0) out += ", latency " + FormatNumber(s.latency * 1e3) + " ms";
  if (s.sample_time > 0) out += ", sensors every " + FormatNumber(s.sample_time * 1e3) + " ms";
  return out;
}

std::string HardwareHash(const PlantHardware& h) {
  const json j = {{"actuators", ActuatorsToJson(h.actuators)},
                  {"sensors", SensorsToJson(h.sensors)}};
  return Fnv1a64Hex(j.dump());
}

}  // namespace adrc
