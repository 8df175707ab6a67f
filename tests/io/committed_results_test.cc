// Every committed result file (results/**/*.json) read back by the current program's readers,
// so that a change of format cannot leave the reference results behind unnoticed:
//   adrc.gains/1            LoadGainSetFile (what every --gains takes), and the nominal model
//                           a tune writes (provenance.nominal_model, read by adrc export)
//   adrc.tune-job/1         LoadTuneJobFile (what tune --resume reads), incl. its scenario
//   adrc.robustness-runs/1  LoadReplayRun of the first and last run of every controller (what
//                           simulate --replay reads)
//   the other schemas       the strict JSON reader, a known "schema" and "program.git_commit"
// and no file records an absolute path (a path of the machine that wrote it). The JSON Schema
// side (an independent validator) is tests/io/validate_with_jsonschema.sh.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "src/io/inputs/gain_set_json.h"
#include "src/io/inputs/model_file_json.h"
#include "src/io/inputs/tune_job_json.h"
#include "src/io/json/json_reader.h"
#include "src/io/reports/robustness_runs_json.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> CommittedResultFiles() {
  std::vector<fs::path> files;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(ADRC_SOURCE_DIR) / "results")) {
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Relative(const fs::path& file) {
  return fs::relative(file, ADRC_SOURCE_DIR).generic_string();
}

// The JSON paths of string values that are absolute paths ("/…").
void FindAbsolutePaths(const nlohmann::json& j, const std::string& path,
                       std::vector<std::string>* found) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) FindAbsolutePaths(value, path + "." + key, found);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      FindAbsolutePaths(j[i], path + "[" + std::to_string(i) + "]", found);
  } else if (j.is_string() && j.get<std::string>().starts_with("/")) {
    found->push_back(path + " = \"" + j.get<std::string>() + "\"");
  }
}

void ReadGainSet(const std::string& file) {
  const GainSet gains = LoadGainSetFile(file);
  ASSERT_TRUE(gains.provenance.contains("nominal_model"))
      << file << ": no provenance.nominal_model (what a current tune writes)";
  ModelFileFromJson(gains.provenance.at("nominal_model"), file + " ($.provenance.nominal_model)");
}

void ReadRuns(const std::string& file, const nlohmann::json& j) {
  const std::size_t runs = j.at("runs").size();
  ASSERT_GT(runs, 0u) << file;
  for (const auto& controller : j.at("controllers")) {
    const std::string name = controller.is_object() ? controller.at("name").get<std::string>()
                                                    : controller.get<std::string>();
    for (const std::size_t index : {std::size_t{0}, runs - 1}) {
      const ReplayRun run = LoadReplayRun(file + "#" + std::to_string(index), name);
      EXPECT_EQ(run.index, index) << file;
    }
  }
}

TEST(CommittedResultsTest, EveryResultFileReadsWithTheCurrentReaders) {
  const std::set<std::string> other_schemas = {"adrc.compare/1", "adrc.robustness/1",
                                               "adrc.tune-summary/1"};
  const std::vector<fs::path> files = CommittedResultFiles();
  ASSERT_GE(files.size(), 30u) << "results/ should hold the committed reference results";
  std::set<std::string> seen;
  for (const fs::path& path : files) {
    const std::string file = Relative(path);
    SCOPED_TRACE(file);
    nlohmann::json j;
    ASSERT_NO_THROW(j = ParseJsonStrict(ReadTextFile(path, "result file"), file));
    ASSERT_TRUE(j.is_object() && j.contains("schema") && j.at("schema").is_string());
    const std::string schema = j.at("schema").get<std::string>();
    seen.insert(schema);
    try {
      if (schema == "adrc.gains/1") {
        ReadGainSet(file);
      } else if (schema == "adrc.tune-job/1") {
        LoadTuneJobFile(file);
      } else if (schema == "adrc.robustness-runs/1") {
        ReadRuns(file, j);
      } else {
        EXPECT_TRUE(other_schemas.count(schema)) << "unknown schema " << schema;
        EXPECT_TRUE(j.contains("program") && j.at("program").contains("git_commit"));
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "refused by the current reader: " << e.what();
    }
    std::vector<std::string> absolute;
    FindAbsolutePaths(j, "$", &absolute);
    EXPECT_TRUE(absolute.empty()) << "absolute paths recorded: " << absolute.front();
  }
  for (const char* schema : {"adrc.gains/1", "adrc.tune-job/1", "adrc.robustness-runs/1"})
    EXPECT_TRUE(seen.count(schema)) << "no committed " << schema << " file was checked";
}

}  // namespace
}  // namespace adrc
