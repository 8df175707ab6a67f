// `adrc tune --resume DIR` checks DIR/job.json by the rules of the command line and every member
// of DIR/checkpoint.json (and of a Pareto sweep's pareto-checkpoint.json) before any work: a
// tampered file is refused with exit 2, naming the file and the JSON path, and nothing in DIR
// changes; an untouched checkpoint still resumes to the same result as an uninterrupted job.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

// A 2 s ladrc tune job of `budget` evaluations into dir/name; returns its arguments.
std::string TuneJob(const TempDir& dir, const std::string& name, const std::string& extra) {
  return "tune " + Quote(ShortPaperAhead(dir, 2)) +
         " --controller ladrc --train-seeds 1 --validate-seeds 1 --checkpoint-every 1 " + extra +
         " --out " + Quote(dir / name);
}

// Copies the job directory `from` to `to` with `edit` applied to its file `file`.
template <typename Edit>
void CopyEdited(const fs::path& from, const fs::path& to, const std::string& file, Edit edit) {
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
  json j = ReadJson(to / file);
  edit(j);
  WriteFile(to / file, j.dump(1));
}

// `tune --resume dir` is refused (exit 2) with `message` after "<dir>/<file>: ", and leaves dir
// as it was.
void ExpectResumeRefused(const TempDir& dir, const fs::path& job, const std::string& file,
                         const std::string& message) {
  std::vector<std::pair<fs::path, std::string>> before;
  for (const auto& e : fs::recursive_directory_iterator(job)) {
    if (e.is_regular_file()) before.emplace_back(e.path(), ReadFile(e.path()));
  }
  const CommandResult r = RunAdrc(dir, "tune --resume " + Quote(job));
  EXPECT_EQ(r.exit_code, 2) << message << ": " << r.err;
  EXPECT_TRUE(Contains(r.err, {(job / file).string() + ": " + message})) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(job)) files += e.is_regular_file();
  EXPECT_EQ(files, before.size()) << message;
  for (const auto& [path, text] : before) EXPECT_EQ(ReadFile(path), text) << path;
}

TEST(TuneResumeCli, ATamperedJobOrCheckpointIsRefusedWithItsPathAndAValidOneResumesToTheSameBytes) {
  const TempDir dir;
  const CommandResult full = RunAdrc(dir, TuneJob(dir, "full", "--budget 4"));
  ASSERT_EQ(full.exit_code, 0) << full.err;
  ASSERT_EQ(ReadJson(dir / "full" / "checkpoint.json")["history"].size(), 4u);

  // An interrupted job: its first two evaluations; resumed, the same gains as without a break.
  CopyEdited(dir / "full", dir / "resumed", "checkpoint.json",
             [](json& j) { j["history"].erase(j["history"].begin() + 2, j["history"].end()); });
  for (const char* f : {"gains.json", "summary.json", "history.csv"})
    fs::remove(dir / "resumed" / f);
  const CommandResult resumed = RunAdrc(dir, "tune --resume " + Quote(dir / "resumed"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.err, {"resuming, replaying 2 evaluations"}));
  // The same bytes but for the wall time and the count of replayed evaluations.
  const auto without_timing = [](const fs::path& gains) {
    json j = ReadJson(gains);
    EXPECT_TRUE(j["provenance"]["summary"].contains("wall_time"));
    j["provenance"]["summary"].erase("wall_time");
    j["provenance"]["summary"].erase("replayed_evaluations");
    return j.dump(2);
  };
  EXPECT_EQ(without_timing(dir / "resumed" / "gains.json"),
            without_timing(dir / "full" / "gains.json"));
  EXPECT_EQ(
      ReadJson(dir / "resumed" / "gains.json")["provenance"]["summary"]["replayed_evaluations"], 2);

  const fs::path bad = dir / "bad";
  const struct {
    const char* pointer;
    json value;
    const char* message;
  } job_cases[] = {
      {"/budget", -5, "$.budget = -5: must be >= 1"},
      {"/train_seeds", 0, "$.train_seeds = 0: must be in [1, 100000]"},
      {"/validate_seeds", 0, "$.validate_seeds = 0: must be in [1, 100000]"},
      {"/seed", "x", "$.seed = \"x\": must be an integer in [0, 18446744073709551615]"},
      {"/weights", {1, -1}, "$.weights = 1,-1: both must be >= 0"},
      {"/scenario/plant/m0", 0, "$.scenario: $.plant.m0 = 0: must be > 0"},
  };
  for (const auto& c : job_cases) {
    CopyEdited(dir / "full", bad, "job.json",
               [&](json& j) { j[json::json_pointer(c.pointer)] = c.value; });
    ExpectResumeRefused(dir, bad, "job.json", c.message);
  }
  CopyEdited(dir / "full", bad, "job.json", [](json& j) { j.erase("budget"); });
  ExpectResumeRefused(dir, bad, "job.json", "$.budget: missing required key");

  const struct {
    const char* pointer;
    json value;  // null: erase the member
    const char* message;
  } checkpoint_cases[] = {
      {"/history/0/stage", nullptr, "$.history[0].stage: missing required key"},
      {"/history/1/x/0", 7, "$.history[1].x[0] = 7: must be in [0, 1]"},
      {"/history/1/x", {0.5}, "$.history[1].x = [0.5]: must be an array of 3 elements (got 1)"},
      {"/history/2/objective", "low", "$.history[2].objective = \"low\": must be a number"},
      {"/history/3/diverged", 2, "$.history[3].diverged = 2: must be an integer in [0, 1]"},
      {"/schema", nullptr, "$.schema: missing required key"},
  };
  for (const auto& c : checkpoint_cases) {
    CopyEdited(dir / "full", bad, "checkpoint.json", [&](json& j) {
      const json::json_pointer at(c.pointer);
      if (c.value.is_null()) {
        j[at.parent_pointer()].erase(at.back());
      } else {
        j[at] = c.value;
      }
    });
    ExpectResumeRefused(dir, bad, "checkpoint.json", c.message);
  }
  CopyEdited(dir / "full", bad, "checkpoint.json",
             [](json& j) { j["history"].push_back(j["history"][3]); });
  ExpectResumeRefused(dir, bad, "checkpoint.json", "$.history = [");
}

TEST(TuneResumeCli, ATamperedParetoSweepIsRefusedWithItsPath) {
  const TempDir dir;
  const CommandResult sweep =
      RunAdrc(dir, TuneJob(dir, "sweep", "--budget 4 --pareto total_variation --points 2"));
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const fs::path bad = dir / "bad";
  CopyEdited(dir / "sweep", bad, "job.json", [](json& j) { j["pareto"]["points"] = 1; });
  ExpectResumeRefused(dir, bad, "job.json", "$.pareto.points = 1: must be in [2, 50]");
  CopyEdited(dir / "sweep", bad, "job.json", [](json& j) { j["pareto"]["points"] = 3; });
  ExpectResumeRefused(dir, bad, "job.json", "$.pareto.points = 3: at most --budget / 2 = 2");
  CopyEdited(dir / "sweep", bad, "job.json", [](json& j) { j["pareto"]["metric"] = "speed"; });
  ExpectResumeRefused(dir, bad, "job.json", "$.pareto.metric = \"speed\": not a metric of a front");
  CopyEdited(dir / "sweep", bad, "job.json", [](json& j) { j["pareto"].erase("points"); });
  ExpectResumeRefused(dir, bad, "job.json", "$.pareto.points: missing required key");

  const struct {
    const char* pointer;
    json value;
    const char* message;
  } cases[] = {
      {"/finished/0/best_x/1", 1.5, "$.finished[0].best_x[1] = 1.5: must be in [0, 1]"},
      {"/finished/1/index", 0, "$.finished[1].index = 0: must be 1 (the points in order)"},
      {"/finished/0/training/metric", -1, "$.finished[0].training.metric = -1: must be >= 0"},
      {"/finished/0/evaluations", 99,
       "$.finished[0].evaluations = 99: must be an integer in [0, 4]"},
      {"/finished/0/archive/0/x", {0.5}, "$.finished[0].archive[0].x = [0.5]: must be an array"},
      {"/finished/0/feasible", "yes", "$.finished[0].feasible = \"yes\": must be"},
  };
  for (const auto& c : cases) {
    CopyEdited(dir / "sweep", bad, "pareto-checkpoint.json",
               [&](json& j) { j[json::json_pointer(c.pointer)] = c.value; });
    ExpectResumeRefused(dir, bad, "pareto-checkpoint.json", c.message);
  }
  CopyEdited(dir / "sweep", bad, "pareto-checkpoint.json",
             [](json& j) { j["finished"].push_back(j["finished"][1]); });
  ExpectResumeRefused(dir, bad, "pareto-checkpoint.json", "$.finished = [{\"archive\"");
}

TEST(TuneResumeCli, AFirstPointSweepRefusesPointsOutOfOrderWithTheirPath) {
  const TempDir dir;
  const CommandResult sweep = RunAdrc(
      dir,
      TuneJob(dir, "sweep", "--budget 6 --pareto total_variation --points 3 --pareto-start first"));
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const fs::path bad = dir / "bad";
  CopyEdited(dir / "sweep", bad, "job.json", [](json& j) { j["pareto"]["start"] = "middle"; });
  ExpectResumeRefused(dir, bad, "job.json", "$.pareto.start = \"middle\": allowed: chain, first");
  const struct {
    const char* pointer;
    json value;
    const char* message;
  } cases[] = {
      {"/finished/0/index", 1, "$.finished[0].index = 1: must be 0 (the points in order)"},
      {"/finished/2/index", 1, "$.finished[2].index = 1: must be > 1 (the points in order)"},
      {"/finished/2/index", 3, "$.finished[2].index = 3: must be an integer in [0, 2]"},
  };
  for (const auto& c : cases) {
    CopyEdited(dir / "sweep", bad, "pareto-checkpoint.json",
               [&](json& j) { j[json::json_pointer(c.pointer)] = c.value; });
    ExpectResumeRefused(dir, bad, "pareto-checkpoint.json", c.message);
  }
}

}  // namespace
}  // namespace adrc
