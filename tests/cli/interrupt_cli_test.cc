// Ctrl-C and memory on large jobs through the built binary (ADRC_BINARY): a robustness study that
// cannot fit in memory is refused at once (exit 2, naming --runs, the estimate and the memory
// available); SIGINT stops a large study within seconds with exit 130 and a consistent partial
// output set; a study whose every run is an envelope run, resumed after SIGINT, simulates only
// the missing runs and ends byte-identical to an uninterrupted one.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "src/batch/study_memory.h"
#include "src/common/available_memory.h"
#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

std::string ShortScenario(const TempDir& dir, double duration) {
  return Quote(WriteEditedScenario(dir, "scenarios/paper.json", "short.json", [&](json& j) {
    j["simulation"]["duration"] = duration;
    j["name"] = "short";
  }));
}

struct Interrupted {
  int exit_code = -1;
  double stop_seconds = 0.0;  ///< from SIGINT to the end of the process
  std::string out;
};

// Runs `adrc <args>` in the background, waits until its stdout holds `ready` (the job has
// started: the interrupt handler is installed), `delay` seconds more, then sends SIGINT and
// waits for it.
Interrupted RunAndInterrupt(const TempDir& dir, const std::string& args, const std::string& ready,
                            double delay) {
  const std::string out = (dir / "bg.out").string(), rc = (dir / "bg.rc").string(),
                    took = (dir / "bg.took").string();
  const std::string script =
      AdrcBinary() + " " + args + " >" + Quote(out) + " 2>/dev/null & pid=$!; " +
      "for i in $(seq 1 1200); do grep -q " + Quote(ready) + " " + Quote(out) +
      " 2>/dev/null && break; sleep 0.05; done; sleep " + std::to_string(delay) +
      "; t0=$(date +%s%N); kill -INT $pid; wait $pid; echo $? >" + Quote(rc) +
      "; echo $(( $(date +%s%N) - t0 )) >" + Quote(took);
  EXPECT_EQ(std::system(("sh -c " + Quote(script)).c_str()), 0);
  Interrupted r;
  r.exit_code = std::stoi(ReadFile(rc));
  r.stop_seconds = std::stod(ReadFile(took)) * 1e-9;
  r.out = ReadFile(out);
  return r;
}

constexpr const char* kStudyOutputs[] = {"report.json", "runs.json", "report.md"};

// Runs `job` (a robustness command ending in --out) into DIR/out to the end and returns its
// outputs by name; DIR/out is removed afterwards, for the interrupted run of the same job.
std::map<std::string, std::string> UninterruptedOutputs(const TempDir& dir,
                                                        const std::string& job) {
  EXPECT_EQ(RunAdrc(dir, job + Quote(dir / "out")).exit_code, 0);
  std::map<std::string, std::string> whole;
  for (const char* f : kStudyOutputs) whole[f] = ReadFile(dir / "out" / f);
  fs::remove_all(dir / "out");
  return whole;
}

TEST(InterruptCli, AStudyThatCannotFitIsRefusedAtOnce) {
  TempDir dir;
  const std::optional<AvailableMemory> available = QueryAvailableMemory();
  if (available && available->bytes > 200'000'000'000ULL) GTEST_SKIP() << "fits here";
  const auto t0 = std::chrono::steady_clock::now();
  const CommandResult r =
      RunAdrc(dir, "robustness scenarios/paper.json --controllers all --runs 10000000 --out " +
                       Quote(dir / "out"));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, {"--runs = 10000000 with 4 controllers", "GB of memory",
                               "available (", "docs/robustness.md#memory"}));
  EXPECT_LT(took, 5.0);  // no sampling, no allocation
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(InterruptCli, SigintStopsALargeStudyWithinSecondsWithAConsistentPartialOutput) {
  TempDir dir;
  const Interrupted r = RunAndInterrupt(
      dir,
      "robustness " + ShortScenario(dir, 0.05) +
          " --controllers all --runs 100000 --perturb masses=20% --threads 2 --no-figures --out " +
          Quote(dir / "out"),
      "robustness:", 0.5);
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_LT(r.stop_seconds, 5.0);  // about 0.3 s on a quiet machine
  const json report = ReadJson(dir / "out/report.json");
  const json runs = ReadJson(dir / "out/runs.json");
  EXPECT_EQ(report["partial"], true);
  EXPECT_EQ(runs["partial"], true);
  long most = 0;
  for (const json& c : report["controllers"]) most = std::max<long>(most, c["runs_finished"]);
  EXPECT_EQ(static_cast<long>(runs["runs"].size()), most);
  EXPECT_LT(most, 100000);
  const json traces = ReadJson(dir / "out/envelope-traces.json");
  EXPECT_EQ(traces["schema"], "adrc.robustness-traces/1");
  EXPECT_LE(traces["traces"].size(), 400u);
}

TEST(InterruptCli, AResumedStudyOfEnvelopeRunsOnlySimulatesTheMissingOnes) {
  TempDir dir;
  const std::string job = "robustness " + ShortScenario(dir, 2.0) +
                          " --controllers adrc,ladrc --runs 150 --envelope-runs 200 --perturb "
                          "masses=20% --threads 2 --quiet --out ";
  const std::string out = Quote(dir / "out");
  std::map<std::string, std::string> whole = UninterruptedOutputs(dir, job);
  const Interrupted r = RunAndInterrupt(dir, job + out, "robustness:", 0.1);
  ASSERT_EQ(r.exit_code, 130) << "the batch ended before the SIGINT";
  const long finished = ReadJson(dir / "out/runs.json")["runs"].size();
  ASSERT_TRUE(fs::exists(dir / "out/envelope-traces.json"));

  const CommandResult resumed = RunAdrc(dir, job + out + " --resume");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.out, {"(0 of them again"})) << resumed.out;
  EXPECT_TRUE(Contains(resumed.out, {"simulated"})) << resumed.out;
  EXPECT_LT(finished, 150);
  for (const char* f : kStudyOutputs) {
    EXPECT_EQ(ReadFile(dir / "out" / f), whole[f]) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "out/envelope-traces.json"));  // complete: nothing to resume
}

// The analysis after the last run (its bootstrap) does not poll the flag: the runs are saved
// first, so a signal then ends the process at once, and --resume writes the report from them
// without simulating anything, the same bytes as a study never interrupted.
TEST(InterruptCli, SigintDuringTheAnalysisEndsAtOnceAndTheResumeSimulatesNothing) {
  TempDir dir;
  const std::string job = "robustness " + ShortScenario(dir, 0.2) +
                          " --controllers fuzzy-adrc,adrc --runs 200 --bootstrap 300000 "
                          "--perturb masses=20% --threads 2 --no-figures --out ";
  const std::string out = Quote(dir / "out");
  std::map<std::string, std::string> whole = UninterruptedOutputs(dir, job);

  const Interrupted r = RunAndInterrupt(dir, job + out, "every run finished", 0.05);
  EXPECT_EQ(r.exit_code, 130);
  EXPECT_LT(r.stop_seconds, 2.0);  // 12 ms measured
  EXPECT_TRUE(fs::exists(dir / "out/INCOMPLETE"));
  EXPECT_FALSE(fs::exists(dir / "out/report.json"));
  EXPECT_EQ(ReadFile(dir / "out/runs.json"), whole["runs.json"]);

  const CommandResult resumed = RunAdrc(dir, job + out + " --resume --quiet");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.out, {"simulating 0 (0 of them again"})) << resumed.out;
  for (const char* f : kStudyOutputs) {
    EXPECT_EQ(ReadFile(dir / "out" / f), whole[f]) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "out/INCOMPLETE"));
}

}  // namespace
}  // namespace adrc
