// Every command checks all of its input before any work: a bad option, a bad scenario or an
// output path that cannot be written is refused (exit 2, or 1 for a usage error) with nothing
// written to stdout and no output directory or file left behind; the output directory is made
// only after every check.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using namespace cli_test;  // NOLINT(build/namespaces)

// Runs `adrc <command> <bad>` for each of `bad` with `--out DIR/out` (or `out` given in the
// command) and expects a refusal that leaves nothing behind: only the files that were there.
void ExpectRefusedLeavingNothing(const TempDir& dir, const std::string& command,
                                 const std::vector<std::string>& bad, const std::string& out_arg) {
  std::vector<fs::path> before;
  for (const auto& e : fs::recursive_directory_iterator(dir.path())) before.push_back(e.path());
  for (const std::string& option : bad) {
    const CommandResult r = RunAdrc(dir, command + " " + option + " " + out_arg);
    EXPECT_TRUE(r.exit_code == 2 || r.exit_code == 1)
        << command << " " << option << ": exit " << r.exit_code << "\n"
        << r.err;
    EXPECT_FALSE(r.err.empty()) << command << " " << option;
    EXPECT_TRUE(r.out.empty()) << command << " " << option << ": " << r.out;
    std::vector<fs::path> after;
    for (const auto& e : fs::recursive_directory_iterator(dir.path())) after.push_back(e.path());
    EXPECT_EQ(after.size(), before.size()) << command << " " << option << " left a file behind";
    for (const fs::path& p : after) {
      EXPECT_NE(std::find(before.begin(), before.end(), p), before.end())
          << command << " " << option << " left " << p;
    }
  }
}

std::string OutArg(const TempDir& dir) { return "--out " + Quote(dir / "out" / "sub"); }

TEST(EarlyRefusalCli, SimulateLeavesNoDirectoryOnABadInput) {
  const TempDir dir;
  const std::string s = Quote(ShortPaperAhead(dir, 2));
  WriteFile(dir / "bad.json", "{\"plant\": {\"m0\": -3}}");
  ExpectRefusedLeavingNothing(dir, "simulate",
                              {s + " --controller nope", s + " --gains " + Quote(dir / "no.json"),
                               s + " --model " + Quote(dir / "no.json"), Quote(dir / "bad.json"),
                               s + " --replay " + Quote(dir / "no.json#0")},
                              OutArg(dir));
}

TEST(EarlyRefusalCli, CompareLeavesNoDirectoryOnABadInput) {
  const TempDir dir;
  const std::string s = Quote(ShortPaperAhead(dir, 2));
  ExpectRefusedLeavingNothing(
      dir, "compare " + s,
      {"--seeds 0", "--threads -1", "--controllers nope", "--gains " + Quote(dir / "no.json")},
      OutArg(dir));
}

TEST(EarlyRefusalCli, RobustnessLeavesNoDirectoryOnABadInput) {
  const TempDir dir;
  const std::string s = Quote(ShortPaperAhead(dir, 2));
  ExpectRefusedLeavingNothing(dir, "robustness " + s,
                              {"--runs 0", "--sampling nope", "--perturb m0=abc", "--threads -1",
                               "--worst -1", "--bootstrap -1", "--controllers nope", "--resume"},
                              OutArg(dir));
}

TEST(EarlyRefusalCli, TuneLeavesNoDirectoryOnABadInput) {
  const TempDir dir;
  const std::string s = Quote(ShortPaperAhead(dir, 2)) + " --controller ladrc";
  ExpectRefusedLeavingNothing(
      dir, "tune " + s,
      {"--budget 0", "--threads -1", "--checkpoint-every 0", "--train-seeds 0",
       "--validate-seeds 0", "--objective nope", "--weights 1", "--algorithm GN_NOPE",
       "--pareto nope", "--pareto total_variation --points 1", "--points 3",
       "--constraint 'rms<=3'", "--perturb m0=abc", "--space " + Quote(dir / "no.json")},
      OutArg(dir));
  ExpectRefusedLeavingNothing(dir, "tune --resume", {Quote(dir / "out" / "sub")}, "");
}

TEST(EarlyRefusalCli, IdentifyLeavesNoDirectoryOnABadInput) {
  const TempDir dir;
  WriteFile(dir / "log.csv", "t,V\n0,0\n");
  const std::string log = "--log " + Quote(dir / "log.csv");
  ExpectRefusedLeavingNothing(dir, "identify",
                              {"--log " + Quote(dir / "no.csv"), log + " --window 0",
                               log + " --method nope", log + " --threads -1", log},
                              OutArg(dir));
}

TEST(EarlyRefusalCli, ExportLeavesNoFileOnABadInput) {
  const TempDir dir;
  const std::string gains = Quote(SourceDir() / "results/robot/tune-adrc/gains.json");
  ExpectRefusedLeavingNothing(
      dir, "export",
      {gains + " --format nope", gains + " --format ros2-yaml --node-name 9x",
       Quote(dir / "no.json") + " --format yaml"},
      "--out " + Quote(dir / "out" / "gains.yaml"));
}

TEST(EarlyRefusalCli, ExciteChecksEverythingBeforeTheDesign) {
  const TempDir dir;
  const std::string s = Quote(ShortPaperAhead(dir, 2));
  WriteFile(dir / "file", "a file\n");
  fs::create_directories(dir / "existing");
  ExpectRefusedLeavingNothing(dir, "excite " + s,
                              {"--harmonics 0", "--duration 1e9", "--channels nope",
                               "--max-torque 1,2", "--theta2-range 1,0", "--budget 0"},
                              "--out " + Quote(dir / "out" / "log.csv"));
  // An output path that cannot be written: refused before the design (which would take seconds),
  // naming the option.
  const struct {
    std::string args, message;
  } targets[] = {
      {"--out " + Quote(dir / "existing"),
       "--out " + (dir / "existing").string() + ": is a directory; give the path of a file"},
      {"--out " + Quote(dir / "file" / "log.csv"),
       "--out " + (dir / "file" / "log.csv").string() + ": cannot create its directory"},
      {"--out " + Quote(dir / "log.csv") + " --design " + Quote(dir / "file" / "d.json"),
       "--design " + (dir / "file" / "d.json").string() + ": cannot create its directory"},
  };
  for (const auto& t : targets) {
    const CommandResult r = RunAdrc(dir, "excite " + s + " " + t.args);
    EXPECT_EQ(r.exit_code, 2) << t.args << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, {t.message})) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "log.csv"));
  EXPECT_EQ(ReadFile(dir / "file"), "a file\n");
  EXPECT_TRUE(fs::is_empty(dir / "existing"));
}

}  // namespace
}  // namespace adrc
