// Signals and the consistency of an output folder: SIGTERM and SIGHUP stop a job like SIGINT
// (partial results, exit 128 + signal); a process ended by a signal removes its temporary
// files; a SIGKILL's leftovers are removed by the next run in that folder; a folder being
// written (or left half-written) holds INCOMPLETE, and readers refuse its files.
#include <gtest/gtest.h>

#include <csignal>
#include <string>
#include <vector>

#include "tests/cli/cli_test_util.h"

namespace adrc::cli_test {
namespace {

using nlohmann::json;

// The temporary files (".NAME.tmp.PID.N") directly in `dir`.
std::vector<std::string> TemporaryFiles(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) names.push_back(name);
  }
  return names;
}

// Runs `adrc <args>` in the background, waits until the shell test `ready` holds (at most 60 s),
// sends `signal` and returns the exit status the shell reports (128 + signal when the process
// was killed); stdout and stderr go to dir/bg.out and dir/bg.err.
int SignalWhen(const TempDir& dir, const std::string& args, const std::string& ready,
               const std::string& signal) {
  const fs::path rc = dir / "bg.rc";
  const std::string script = AdrcBinary() + " " + args + " >" + Quote(dir / "bg.out") + " 2>" +
                             Quote(dir / "bg.err") + " & pid=$!; for i in $(seq 1 1200); do " +
                             ready + " && break; sleep 0.05; done; kill -" + signal +
                             " $pid; wait $pid; echo $? >" + Quote(rc);
  EXPECT_EQ(std::system(("sh -c " + Quote(script)).c_str()), 0);
  return std::stoi(ReadFile(rc));
}

// The shell test "a temporary file of trace.csv exists in `out`".
std::string TraceTempExists(const fs::path& out) {
  return "ls -a " + Quote(out) + " 2>/dev/null | grep -q '^\\.trace\\.csv\\.tmp\\.'";
}

fs::path LongScenario(const TempDir& dir) {
  return WriteEditedScenario(dir, "scenarios/paper.json", "long.json",
                             [](json& j) { j["simulation"]["duration"] = 300; });
}

TEST(SignalsCli, SigtermAndSighupStopARobustnessBatchLikeSigint) {
  const TempDir dir;
  const fs::path s = WriteEditedScenario(dir, "scenarios/paper.json", "s.json",
                                         [](json& j) { j["simulation"]["duration"] = 10; });
  // Under nohup the children would inherit "ignore SIGHUP" (which adrc keeps): reset it.
  const auto old_hup = std::signal(SIGHUP, SIG_DFL);
  for (const auto& [signal, code] : {std::pair{"TERM", 143}, std::pair{"HUP", 129}}) {
    const fs::path out = dir / signal;
    const int rc =
        SignalWhen(dir,
                   "robustness " + Quote(s) +
                       " --controllers adrc --runs 100000 --threads 2 --no-figures "
                       "--out " +
                       Quote(out),
                   "grep -q 'robustness: [1-9][0-9]*/' " + Quote(dir / "bg.err"), signal);
    EXPECT_EQ(rc, code) << signal << ReadFile(dir / "bg.err");
    EXPECT_TRUE(Contains(ReadFile(dir / "bg.out"), {"interrupted: partial report"})) << signal;
    EXPECT_EQ(ReadJson(out / "report.json")["partial"], true) << signal;
    EXPECT_FALSE(fs::exists(out / "INCOMPLETE")) << signal;  // a clean stop: a consistent set
    EXPECT_TRUE(TemporaryFiles(out).empty()) << signal;
  }
  std::signal(SIGHUP, old_hup);
}

// simulate does not stop cleanly: a signal ends it, after it removed its open temporary file
// (the trace); the folder stays marked incomplete, and the previous result is not replaced.
TEST(SignalsCli, SigtermEndsSimulateWithoutLeavingTemporaryFiles) {
  const TempDir dir;
  const fs::path out = dir / "out";
  const fs::path short_scenario = WriteEditedScenario(
      dir, "scenarios/paper.json", "short.json", [](json& j) { j["simulation"]["duration"] = 2; });
  ASSERT_EQ(RunAdrc(dir, "simulate " + Quote(short_scenario) + " --no-figures --out " + Quote(out))
                .exit_code,
            0);
  EXPECT_FALSE(fs::exists(out / "INCOMPLETE"));
  const std::string result = ReadFile(out / "result.json");
  const int rc = SignalWhen(dir, "simulate " + Quote(LongScenario(dir)) + " --out " + Quote(out),
                            TraceTempExists(out), "TERM");
  EXPECT_EQ(rc, 143) << ReadFile(dir / "bg.err");
  EXPECT_TRUE(TemporaryFiles(out).empty());
  EXPECT_EQ(ReadFile(out / "result.json"), result);
  EXPECT_TRUE(Contains(ReadFile(out / "INCOMPLETE"), {"adrc simulate is writing this folder"}));
}

// A SIGKILL cannot be caught: its temporary trace stays, and the next run there removes it.
TEST(SignalsCli, TheNextRunRemovesTheTemporaryFilesOfAKilledOne) {
  const TempDir dir;
  const fs::path out = dir / "out";
  const int rc = SignalWhen(dir, "simulate " + Quote(LongScenario(dir)) + " --out " + Quote(out),
                            TraceTempExists(out), "KILL");
  EXPECT_EQ(rc, 128 + 9);
  ASSERT_EQ(TemporaryFiles(out).size(), 1u);
  EXPECT_TRUE(fs::exists(out / "INCOMPLETE"));
  const fs::path s = WriteEditedScenario(dir, "scenarios/paper.json", "short.json",
                                         [](json& j) { j["simulation"]["duration"] = 2; });
  const CommandResult again =
      RunAdrc(dir, "simulate " + Quote(s) + " --no-trace --out " + Quote(out));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(TemporaryFiles(out).empty());
  EXPECT_FALSE(fs::exists(out / "INCOMPLETE"));
}

// Readers refuse the files of a folder marked incomplete (exit 2, naming the marker).
TEST(SignalsCli, ReadersRefuseFilesOfAnIncompleteFolder) {
  const TempDir dir;
  const fs::path tune = dir / "tune";
  fs::create_directories(tune);
  fs::copy_file(SourceDir() / "results/tune-paper-adrc/gains.json", tune / "gains.json");
  WriteFile(tune / "INCOMPLETE", "adrc tune is writing this folder\n");
  const fs::path s = WriteEditedScenario(dir, "scenarios/paper.json", "short.json",
                                         [](json& j) { j["simulation"]["duration"] = 1; });
  const std::string gains = Quote(tune / "gains.json");
  for (const std::string& args :
       {"simulate " + Quote(s) + " --no-trace --gains " + gains + " --out " + Quote(dir / "sim"),
        "export " + gains + " --format json"}) {
    const CommandResult r = RunAdrc(dir, args);
    EXPECT_EQ(r.exit_code, 2) << args << r.err;
    EXPECT_TRUE(Contains(
        r.err, {"gain-set file in a folder that is incomplete", (tune / "INCOMPLETE").string()}))
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "sim"));
  fs::remove(tune / "INCOMPLETE");
  const CommandResult ok = RunAdrc(dir, "simulate " + Quote(s) + " --no-trace --gains " + gains +
                                            " --out " + Quote(dir / "sim"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_FALSE(fs::exists(dir / "sim" / "INCOMPLETE"));
}

}  // namespace
}  // namespace adrc::cli_test
