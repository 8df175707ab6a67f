// Bad input to identification: every case gives an InputError (or, for data without
// excitation, warnings/errors) whose message says what is wrong and where — never a silent
// estimate. Also model files (LoadModelFile) and the option parsers.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "optim/identification/identifier.h"
#include "src/common/input_error.h"
#include "src/io/inputs/identification_log.h"
#include "src/io/inputs/model_file_json.h"
#include "src/io/json/json_writing.h"
#include "tests/optim/identification_test_util.h"

namespace adrc {
namespace {

using testing_util::MakeLog;

// Runs `f` and returns the InputError message ("" and a failure if none was thrown).
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

#define EXPECT_HAS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

// A small valid log text: `rows` rows at 1 kHz of a slowly moving robot.
std::string LogText(int rows, bool force = true) {
  std::vector<LogSample> s(static_cast<std::size_t>(rows));
  for (int k = 0; k < rows; ++k) {
    const double t = 1e-3 * k;
    s[static_cast<std::size_t>(k)].t = t;
    s[static_cast<std::size_t>(k)].q << 0.1 * t, 0.0, 0.2 * std::sin(t), 0.3 * std::sin(2 * t), 0.5;
    s[static_cast<std::size_t>(k)].v << std::cos(t), std::sin(t), 0.6 * std::cos(2 * t), 0.0;
    s[static_cast<std::size_t>(k)].tau << 0.1, 0.2, 0.3, 6.0;
  }
  return FormatIdentificationLog(s, force);
}

// Replaces line `line` (1-based) of `text`.
std::string ReplaceLine(const std::string& text, int line, const std::string& replacement) {
  std::string out;
  std::size_t pos = 0;
  for (int l = 1; pos < text.size(); ++l) {
    const std::size_t nl = text.find('\n', pos);
    const std::string current = text.substr(pos, nl - pos);
    out += (l == line ? replacement : current) + "\n";
    pos = nl + 1;
  }
  return out;
}

std::string Line(const std::string& text, int line) {
  std::size_t pos = 0;
  for (int l = 1; l < line; ++l) pos = text.find('\n', pos) + 1;
  return text.substr(pos, text.find('\n', pos) - pos);
}

TEST(IdentificationLogInput, AcceptsTheSimulatorTraceColumnsInAnyOrder) {
  const std::string text =
      "saturated,tau_2,tau_1,tau_r,tau_l,v_j2,v_j1,v_wr,v_wl,q_theta2,q_theta1,"
      "q_phi,q_yc,q_xc,t,e_xa\n"
      "0,6,3,2,1,0.4,0.3,0.2,0.1,0.5,0.4,0.3,0.2,0.1,0,x\n"
      "0,6,3,2,1,0.4,0.3,0.2,0.1,0.5,0.4,0.3,0.2,0.1,0.001,not-a-number\n";
  LogReadOptions o;
  o.min_samples = 2;
  const IdentificationLog log = ParseIdentificationLog(text, "trace.csv", o);
  ASSERT_EQ(log.size(), 2u);
  EXPECT_FALSE(log.has_force);
  EXPECT_EQ(log.samples[1].t, 0.001);
  EXPECT_EQ(log.samples[0].tau[3], 6.0);
  EXPECT_EQ(log.samples[0].q[0], 0.1);
  EXPECT_EQ(log.ignored_columns, (std::vector<std::string>{"e_xa", "saturated"}));
}

TEST(IdentificationLogInput, MissingColumnsAreNamed) {
  const std::string text = "t,q_xc,q_yc,q_phi,q_theta1,q_theta2,v_wl,v_wr,v_j1,tau_l,tau_r,tau_1\n";
  const std::string msg = ErrorOf([&] { ParseIdentificationLog(text, "log.csv", {}); });
  EXPECT_HAS(msg, "log.csv: missing required columns v_j2, tau_2");
  const std::string one_force = LogText(20, true);
  const std::string no_fy =
      ReplaceLine(one_force, 1, Line(one_force, 1).substr(0, Line(one_force, 1).size() - 4));
  EXPECT_HAS(ErrorOf([&] { ParseIdentificationLog(no_fy, "log.csv", {}); }), "F_x without F_y");
  const std::string typo =
      "t,q_xc,q_yc,q_phi,q_theta1,q_theta2,v_wl,v_wr,v_j1,v_j2,tau_l,tau_r,tau_1,tau2\n";
  EXPECT_HAS(ErrorOf([&] { ParseIdentificationLog(typo, "log.csv", {}); }),
             "tau_2 (is \"tau2\" meant?)");
}

TEST(IdentificationLogInput, NonMonotonicTimeGivesTheLine) {
  std::string text = LogText(30);
  // Line 8 holds the sample of t = 0.006; make it go back in time.
  std::string row = Line(text, 8);
  row.replace(0, row.find(','), "0.002");
  text = ReplaceLine(text, 8, row);
  const std::string msg = ErrorOf([&] { ParseIdentificationLog(text, "log.csv", {}); });
  EXPECT_HAS(msg, "log.csv:8: t = 0.002: must be greater than the previous t = 0.005 (line 7)");
  EXPECT_HAS(msg, "strictly increasing");
  LogReadOptions skip;
  skip.skip_bad_rows = true;  // not a bad row: still an error
  EXPECT_HAS(ErrorOf([&] { ParseIdentificationLog(text, "log.csv", skip); }), "log.csv:8:");
}

TEST(IdentificationLogInput, NanRowsAreRejectedWithTheLineOrSkipped) {
  std::string text = LogText(60);
  std::string row = Line(text, 12);
  // Field 9 (v_j1) of line 12 → nan.
  std::size_t pos = 0;
  for (int f = 0; f < 8; ++f) pos = row.find(',', pos) + 1;
  row.replace(pos, row.find(',', pos) - pos, "nan");
  text = ReplaceLine(text, 12, row);
  text = ReplaceLine(text, 30, "0.028,1,2");  // a short row
  const std::string msg = ErrorOf([&] { ParseIdentificationLog(text, "log.csv", {}); });
  EXPECT_HAS(msg, "log.csv:12: v_j1 = nan: not a finite number (--skip-bad-rows drops such rows)");
  LogReadOptions skip;
  skip.skip_bad_rows = true;
  const IdentificationLog log = ParseIdentificationLog(text, "log.csv", skip);
  EXPECT_EQ(log.size(), 58u);
  EXPECT_EQ(log.data_rows, 60u);
  ASSERT_EQ(log.skipped.size(), 2u);
  EXPECT_HAS(log.skipped[0], "line 12: v_j1 = nan");
  EXPECT_HAS(log.skipped[1], "line 30: 3 fields, the header has 16");
  EXPECT_EQ(log.segment_starts, (std::vector<std::size_t>{0, 10, 27}));
  const std::string empty_field = ReplaceLine(LogText(20), 5, ",0,0,0,0,0,0,0,0,0,0,0,0,0,0,0");
  EXPECT_HAS(ErrorOf([&] { ParseIdentificationLog(empty_field, "log.csv", {}); }),
             "log.csv:5: t = \"\": not a number");
}

TEST(IdentificationLogInput, GapsAreRejectedOrSplitTheLog) {
  std::string text = LogText(40);
  std::string row = Line(text, 21);
  row.replace(0, row.find(','), "0.5");
  text = ReplaceLine(text, 21, row);
  // Later rows must stay increasing: shift them too.
  for (int l = 22; l <= 41; ++l) {
    std::string r = Line(text, l);
    r.replace(0, r.find(','), std::to_string(0.5 + 0.001 * (l - 21)));
    text = ReplaceLine(text, l, r);
  }
  const std::string msg = ErrorOf([&] { ParseIdentificationLog(text, "log.csv", {}); });
  EXPECT_HAS(msg, "log.csv:21: t = 0.5: gap of");
  EXPECT_HAS(msg, "--skip-bad-rows splits the log at gaps");
  LogReadOptions skip;
  skip.skip_bad_rows = true;
  const IdentificationLog log = ParseIdentificationLog(text, "log.csv", skip);
  EXPECT_EQ(log.segment_starts, (std::vector<std::size_t>{0, 19}));
  EXPECT_NEAR(log.max_step, 0.001, 1e-9);
}

TEST(IdentificationLogInput, TooFewSamples) {
  EXPECT_HAS(ErrorOf([&] { ParseIdentificationLog(LogText(5), "log.csv", {}); }),
             "log.csv: too few samples: 5 usable data rows (at least 10 are needed)");
  EXPECT_HAS(ErrorOf([&] { ParseIdentificationLog("t,q_xc\n", "log.csv", {}); }),
             "missing required");
  EXPECT_HAS(ErrorOf([&] { ParseIdentificationLog("", "log.csv", {}); }), "empty log");
  // Enough rows to read, too few for the differentiator window / the parameters.
  const IdentificationLog shortlog = ParseIdentificationLog(LogText(80), "log.csv", {});
  EXPECT_HAS(ErrorOf([&] { Identify(shortlog, {}, {}); }),
             "--window = 0.1 s: longer than the log log.csv (its 80 samples span 0.079 s)");
  const IdentificationLog medium = ParseIdentificationLog(LogText(1100), "log.csv", {});
  EXPECT_HAS(ErrorOf([&] { Identify(medium, {}, {}); }),
             "too few samples: 1100 rows give 10 equations");
  EXPECT_HAS(ErrorOf([&] { LoadIdentificationLog("/nonexistent/log.csv", {}); }),
             "/nonexistent/log.csv: cannot read log");
}

TEST(IdentificationOptionsInput, UnknownParameterNamesSuggestTheNearestOne) {
  EXPECT_HAS(ErrorOf([] { ParseIdentificationParameterList("m3"); }),
             "--params: unknown parameter \"m3\" (did you mean \"m0\"?)");
  EXPECT_HAS(ErrorOf([] { ParseIdentificationParameterList("masses,viscos"); }),
             "unknown parameter \"viscos\" (did you mean \"viscous\"?)");
  EXPECT_HAS(ErrorOf([] { ParseIdentificationParameterList("J1,g"); }), "g is known");
  EXPECT_HAS(ErrorOf([] { ParseIdentificationParameterList(" , "); }), "empty parameter list");
  EXPECT_EQ(ParseIdentificationParameterList("J2, masses,J2"), (std::vector<int>{0, 1, 2, 7}));
  EXPECT_EQ(ParseIdentificationParameterList("all").size(), 19u);
  EXPECT_HAS(ErrorOf([] { ParseLossSpec("huber"); }), "the scale K is missing");
  EXPECT_HAS(ErrorOf([] { ParseLossSpec("huber:-1"); }), "must be a number > 0");
  EXPECT_HAS(ErrorOf([] { ParseLossSpec("hubr:1"); }), "did you mean \"huber\"?");
  EXPECT_EQ(ParseLossSpec("cauchy:2.5").ToString(), "cauchy:2.5");
  EXPECT_HAS(ErrorOf([] { ParseIdentificationMethod("output_error"); }),
             "did you mean \"output-error\"?");
}

TEST(IdentificationExcitation, ARobotAtRestIsAnErrorOrAWarningNamingEveryParameter) {
  // Standing still with the arm vertical: nothing can be identified.
  std::vector<LogSample> rows(3000);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].t = 1e-3 * static_cast<double>(k);
    rows[k].q << 1.0, 2.0, 0.3, 0.2, 1.5707963267948966;
  }
  const std::string msg = ErrorOf([&] { Identify(MakeLog(rows), {}, {}); });
  EXPECT_HAS(msg, "no requested parameter is identifiable from this log");
  EXPECT_HAS(msg, "does the robot move?");
  // Standing still with the arm held against gravity: only the gravity torque is informative,
  // which fixes m2 (through m2 g l2/2 cos θ2); every other parameter is named.
  for (LogSample& s : rows) {
    s.q[4] = 0.5;
    s.tau[3] = 4.0 * 9.81 * 0.175 * std::cos(0.5);
  }
  const IdentificationResult r = Identify(MakeLog(rows), {}, {});
  ASSERT_EQ(r.identified.size(), 1u);
  EXPECT_EQ(r.parameters[static_cast<std::size_t>(r.identified[0])].name, "m2");
  EXPECT_NEAR(r.estimate.model.m2, 4.0, 1e-9);
  int named = 0;
  for (const std::string& w : r.warnings)
    named += w.find("is not identifiable") != std::string::npos;
  EXPECT_EQ(named, 9);
  IdentificationOptions strict;
  strict.strict = true;
  const std::string s = ErrorOf([&] { Identify(MakeLog(rows), {}, strict); });
  for (const char* name : {"m0", "m1", "J0", "J1", "J2", "viscous_l", "viscous_2"}) {
    EXPECT_HAS(s, name);
  }
}

// ---------------------------------------------------------------------------------------------
// Model files.

class ModelFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("adrc_model_file_test_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

TEST_F(ModelFileTest, ReadsIdentifiedJsonAndPlainModelFilesExactly) {
  ModelParams m;
  m.m0 = 23.123456789012345;
  m.J1 = 0.0412345678901234;
  m.viscous = {0.01, 0.02, 0.03, 0.04};
  nlohmann::json report = {{"schema", kIdentificationSchema},
                           {"parameters", {{"m0", 1}}},
                           {"model", ModelParamsToJson(m)}};
  const ModelParams a = LoadModelFile(Write("identified.json", DumpJson(report)));
  EXPECT_EQ(a.m0, m.m0);
  EXPECT_EQ(a.J1, m.J1);
  EXPECT_EQ(a.viscous, m.viscous);
  const nlohmann::json plain = {{"description", "hand-made"}, {"model", ModelParamsToJson(m)}};
  EXPECT_EQ(LoadModelFile(Write("plain.json", plain.dump())).m0, m.m0);
}

TEST_F(ModelFileTest, RejectsIncompleteOrInvalidModels) {
  nlohmann::json model = ModelParamsToJson(ModelParams{});
  model.erase("J1");
  std::string path = Write("a.json", nlohmann::json{{"model", model}}.dump());
  EXPECT_HAS(ErrorOf([&] { LoadModelFile(path); }), path + ": $.model.J1: missing required key");
  model = ModelParamsToJson(ModelParams{});
  model["m2"] = -1;
  path = Write("b.json", nlohmann::json{{"model", model}}.dump());
  EXPECT_HAS(ErrorOf([&] { LoadModelFile(path); }), path + ": $.model.m2 = -1: must be > 0");
  model = ModelParamsToJson(ModelParams{});
  model["J3"] = 1;
  path = Write("c.json", nlohmann::json{{"model", model}}.dump());
  EXPECT_HAS(ErrorOf([&] { LoadModelFile(path); }), "$.model.J3 = 1: unknown key (did you mean");
  path = Write("d.json",
               nlohmann::json{{"model", ModelParamsToJson(ModelParams{})}, {"extra", 1}}.dump());
  EXPECT_HAS(ErrorOf([&] { LoadModelFile(path); }), "$.extra = 1: unknown key");
  path = Write("e.json", nlohmann::json{{"schema", "adrc.scenario/1"}, {"model", {}}}.dump());
  EXPECT_HAS(ErrorOf([&] { LoadModelFile(path); }), "unsupported schema");
  path = Write("f.json", "{\"model\": {");
  EXPECT_HAS(ErrorOf([&] { LoadModelFile(path); }), "JSON syntax error");
  path = Write("g.json", "{}");
  EXPECT_HAS(ErrorOf([&] { LoadModelFile(path); }), "$.model: missing required key");
}

}  // namespace
}  // namespace adrc
