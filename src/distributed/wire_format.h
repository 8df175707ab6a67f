#pragma once
// The bytes a run costs on the wire between MPI ranks: fixed-size records of plain data,
// copied field by field into zero-filled structs (padding included), so the same run always
// gives the same bytes and a record decodes to exactly the value that was encoded.
//
//   WireSample  (rank 0 → worker, per run):  what ApplyPerturbation and the run need of a
//               PerturbationSample: index, seed, plant, swept disturbance and hardware.
//   WireResult  (worker → rank 0, per run and configuration): a RunResult.
// Both are sent as raw bytes inside one message per chunk of runs (all ranks run the same
// binary on the same architecture, so there is no byte-order conversion). The sizes are
// kWireSampleBytes and kWireResultBytes (docs/scaling.md uses them).

#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "src/batch/plant_perturbation.h"
#include "src/sim/closed_loop_simulator.h"

namespace adrc::distributed {

struct WireSample {
  std::int32_t index = 0;
  std::uint32_t flags = 0;  ///< bit 0: amplitude, 1: hold interval, 2: hardware, 3: latency
  std::uint64_t seed = 0;
  ModelParams plant;
  double amplitude[2] = {0, 0};
  double hold_interval = 0;
  double latency = 0;
  PlantHardware hardware;
};

struct WireResult {
  std::int32_t status = 0;
  std::int32_t divergence = 0;
  std::int32_t failure = 0;
  std::int32_t unused = 0;
  std::uint64_t seed = 0;
  std::int64_t steps = 0;
  RunMetrics metrics;
  double q[5] = {0, 0, 0, 0, 0};
  double v[4] = {0, 0, 0, 0};
};

static_assert(std::is_trivially_copyable_v<WireSample>);
static_assert(std::is_trivially_copyable_v<WireResult>);
static_assert(std::is_trivially_copyable_v<ControllerConfig>);

inline constexpr std::size_t kWireSampleBytes = sizeof(WireSample);
inline constexpr std::size_t kWireResultBytes = sizeof(WireResult);

/// Appends the wire bytes of `samples` (in order) to *out.
void AppendSamples(std::span<const PerturbationSample> samples, std::vector<char>* out);
/// The samples of `bytes` (a multiple of kWireSampleBytes); only the fields a run uses are set.
std::vector<PerturbationSample> DecodeSamples(std::span<const char> bytes);

/// Appends the wire bytes of `results` (in order) to *out.
void AppendResults(std::span<const RunResult> results, std::vector<char>* out);
/// The results of `bytes` (a multiple of kWireResultBytes).
std::vector<RunResult> DecodeResults(std::span<const char> bytes);

/// Appends the bytes of `configs` (ControllerConfig is plain data) to *out.
void AppendConfigs(std::span<const ControllerConfig> configs, std::vector<char>* out);
std::vector<ControllerConfig> DecodeConfigs(std::span<const char> bytes);

}  // namespace adrc::distributed
