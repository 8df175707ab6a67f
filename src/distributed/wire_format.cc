#include "src/distributed/wire_format.h"

#include <cstring>
#include <stdexcept>

namespace adrc::distributed {

namespace {

// Appends the object representation of a zero-filled record (deterministic padding).
template <typename T>
void AppendRecord(const T& record, std::vector<char>* out) {
  const std::size_t at = out->size();
  out->resize(at + sizeof(T));
  std::memcpy(out->data() + at, &record, sizeof(T));
}

template <typename T>
T Zeroed() {
  T t;
  std::memset(static_cast<void*>(&t), 0, sizeof(T));
  return t;
}

template <typename T, typename F>
auto DecodeRecords(std::span<const char> bytes, F&& convert) {
  if (bytes.size() % sizeof(T) != 0)
    throw std::runtime_error("wire format: a message of " + std::to_string(bytes.size()) +
                             " bytes is not a whole number of records of " +
                             std::to_string(sizeof(T)) + " bytes");
  std::vector<decltype(convert(std::declval<const T&>()))> out;
  out.reserve(bytes.size() / sizeof(T));
  for (std::size_t at = 0; at < bytes.size(); at += sizeof(T)) {
    T record;
    std::memcpy(static_cast<void*>(&record), bytes.data() + at, sizeof(T));
    out.push_back(convert(record));
  }
  return out;
}

WireSample ToWire(const PerturbationSample& s) {
  WireSample w = Zeroed<WireSample>();
  w.index = s.index;
  w.seed = s.seed;
  w.plant = s.plant;
  if (s.disturbance_amplitude) {
    w.flags |= 1u;
    w.amplitude[0] = (*s.disturbance_amplitude)[0];
    w.amplitude[1] = (*s.disturbance_amplitude)[1];
  }
  if (s.hold_interval) {
    w.flags |= 2u;
    w.hold_interval = *s.hold_interval;
  }
  if (s.hardware) {
    w.flags |= 4u;
    w.hardware = *s.hardware;
  }
  if (s.latency) {
    w.flags |= 8u;
    w.latency = *s.latency;
  }
  return w;
}

PerturbationSample FromWire(const WireSample& w) {
  PerturbationSample s;
  s.index = w.index;
  s.seed = w.seed;
  s.plant = w.plant;
  if (w.flags & 1u) s.disturbance_amplitude = std::array<double, 2>{w.amplitude[0], w.amplitude[1]};
  if (w.flags & 2u) s.hold_interval = w.hold_interval;
  if (w.flags & 4u) s.hardware = w.hardware;
  if (w.flags & 8u) s.latency = w.latency;
  return s;
}

WireResult ToWire(const RunResult& r) {
  WireResult w = Zeroed<WireResult>();
  w.status = static_cast<std::int32_t>(r.status);
  w.divergence = static_cast<std::int32_t>(r.divergence);
  w.failure = static_cast<std::int32_t>(r.failure);
  w.seed = r.seed;
  w.steps = r.steps;
  w.metrics = r.metrics;
  for (int i = 0; i < 5; ++i) w.q[i] = r.final_state.q[i];
  for (int i = 0; i < 4; ++i) w.v[i] = r.final_state.v[i];
  return w;
}

RunResult FromWire(const WireResult& w) {
  RunResult r;
  r.status = static_cast<RunStatus>(w.status);
  r.divergence = static_cast<DivergenceReason>(w.divergence);
  r.failure = static_cast<FailureReason>(w.failure);
  r.seed = w.seed;
  r.steps = static_cast<long>(w.steps);
  r.metrics = w.metrics;
  for (int i = 0; i < 5; ++i) r.final_state.q[i] = w.q[i];
  for (int i = 0; i < 4; ++i) r.final_state.v[i] = w.v[i];
  return r;
}

}  // namespace

void AppendSamples(std::span<const PerturbationSample> samples, std::vector<char>* out) {
  for (const PerturbationSample& s : samples) AppendRecord(ToWire(s), out);
}

std::vector<PerturbationSample> DecodeSamples(std::span<const char> bytes) {
  return DecodeRecords<WireSample>(bytes, [](const WireSample& w) { return FromWire(w); });
}

void AppendResults(std::span<const RunResult> results, std::vector<char>* out) {
  for (const RunResult& r : results) AppendRecord(ToWire(r), out);
}

std::vector<RunResult> DecodeResults(std::span<const char> bytes) {
  return DecodeRecords<WireResult>(bytes, [](const WireResult& w) { return FromWire(w); });
}

void AppendConfigs(std::span<const ControllerConfig> configs, std::vector<char>* out) {
  for (const ControllerConfig& c : configs) AppendRecord(c, out);
}

std::vector<ControllerConfig> DecodeConfigs(std::span<const char> bytes) {
  return DecodeRecords<ControllerConfig>(bytes, [](const ControllerConfig& c) { return c; });
}

}  // namespace adrc::distributed
