#pragma once
// Shared by the command-line tests: a per-test scratch directory, file helpers, shell quoting and
// running the built `adrc` (ADRC_BINARY) with stdout and stderr captured.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace adrc::cli_test {

namespace fs = std::filesystem;

inline fs::path SourceDir() { return fs::path(ADRC_SOURCE_DIR); }

/// A scratch directory under the system's temp directory, named after the running test and the
/// process, removed at the end of the test unless the test failed (kept for a post-mortem).
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';  // parameterized tests: "Suite/Test/0"
    }
    path_ = fs::temp_directory_path() / ("adrc_test_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    if (!::testing::Test::HasFailure()) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

inline void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  EXPECT_TRUE(out.good()) << "cannot write " << path;
}

inline nlohmann::json ReadJson(const fs::path& path) {
  return nlohmann::json::parse(ReadFile(path));
}

/// The shipped scenario `source` (relative to the source tree) with `edit` applied to its JSON,
/// written to dir/name; returns that path.
template <typename Edit>
fs::path WriteEditedScenario(const TempDir& dir, const std::string& source, const std::string& name,
                             Edit edit) {
  nlohmann::json j = ReadJson(fs::path(ADRC_SOURCE_DIR) / source);
  edit(j);
  const fs::path path = dir / name;
  WriteFile(path, j.dump(2));
  return path;
}

/// scenarios/paper-ahead.json shortened to `seconds`, written to dir/short.json; returns its path.
inline fs::path ShortPaperAhead(const TempDir& dir, double seconds) {
  return WriteEditedScenario(
      dir, "scenarios/paper-ahead.json", "short.json",
      [seconds](nlohmann::json& j) { j["simulation"]["duration"] = seconds; });
}

/// A shell word: single-quoted, embedded single quotes escaped.
inline std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
inline std::string Quote(const fs::path& p) { return Quote(p.string()); }

/// `adrc`, quoted, for building command lines.
inline std::string AdrcBinary() { return Quote(std::string(ADRC_BINARY)); }

struct CommandResult {
  int exit_code = -1;  ///< the process's exit status; -1 if it did not exit normally
  std::string out;
  std::string err;
};

/// Runs a shell command line with stdout and stderr captured in files of `dir`.
inline CommandResult RunShell(const TempDir& dir, const std::string& command_line) {
  static int counter = 0;
  const std::string tag = std::to_string(counter++);
  const fs::path out = dir / ("stdout." + tag), err = dir / ("stderr." + tag);
  const std::string command = command_line + " >" + Quote(out) + " 2>" + Quote(err);
  const int status = std::system(command.c_str());
  CommandResult r;
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  std::error_code ec;
  fs::remove(out, ec);
  fs::remove(err, ec);
  return r;
}

/// Runs `[prefix] adrc <args>` (args already shell-quoted as needed).
inline CommandResult RunAdrc(const TempDir& dir, const std::string& args,
                             const std::string& prefix = "") {
  return RunShell(dir, prefix + AdrcBinary() + " " + args);
}

/// Runs `adrc <args> --threads 1`, then `--threads 2`; expects both to exit 0 and to write the
/// same bytes into each of `files` (paths relative to `dir`). Returns both results; the files
/// are those of the second run.
inline std::pair<CommandResult, CommandResult> RunAtOneAndTwoThreads(
    const TempDir& dir, const std::string& args, std::initializer_list<std::string> files) {
  std::pair<CommandResult, CommandResult> r;
  r.first = RunAdrc(dir, args + " --threads 1");
  EXPECT_EQ(r.first.exit_code, 0) << r.first.err << r.first.out;
  std::vector<std::string> first;
  for (const std::string& f : files) first.push_back(ReadFile(dir / f));
  r.second = RunAdrc(dir, args + " --threads 2");
  EXPECT_EQ(r.second.exit_code, 0) << r.second.err;
  std::size_t k = 0;
  for (const std::string& f : files) EXPECT_EQ(first[k++], ReadFile(dir / f)) << f;
  return r;
}

/// Every one of `parts` occurs in `text`.
inline ::testing::AssertionResult Contains(const std::string& text,
                                           std::initializer_list<std::string> parts) {
  for (const std::string& p : parts) {
    if (text.find(p) == std::string::npos) {
      return ::testing::AssertionFailure() << "\"" << p << "\" not found in:\n" << text;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace adrc::cli_test
