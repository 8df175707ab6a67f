// Hostile input files (src/io/json/json_reader.h): deep nesting is refused before parsing, without
// a crash and with the byte where the limit is crossed; messages quote a bounded part of a value
// whatever its size or depth; devices, FIFOs, directories and oversize files are refused before
// anything is read, naming the file; a symlink to a regular file reads as the file.
#include "src/io/json/json_reader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "src/io/inputs/scenario_json.h"
#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using cli_test::TempDir;

std::string ReadError(const fs::path& path, std::uint64_t max_bytes = kMaxJsonFileBytes) {
  try {
    ReadTextFile(path, "scenario file", max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string ParseError(const std::string& text) {
  try {
    ParseJsonStrict(text, "deep.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string Nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(JsonReaderTest, NestingOfTheLimitParses) {
  EXPECT_EQ(ParseError(Nested(kMaxJsonDepth)), "(no error)");
}

TEST(JsonReaderTest, NestingBeyondTheLimitIsRefusedAtItsByte) {
  EXPECT_EQ(ParseError(Nested(kMaxJsonDepth + 1)),
            "deep.json:1:65: JSON nesting deeper than 64 levels at byte 65 (the limit for every "
            "JSON input)");
  // Brackets inside strings do not count.
  EXPECT_EQ(ParseError("{\"a\": \"" + std::string(1000, '[') + "\\\"[\"}"), "(no error)");
}

TEST(JsonReaderTest, HundredThousandDeepScenarioFileIsRefusedWithoutACrash) {
  TempDir dir;
  const fs::path path = dir / "deep.json";
  {
    std::ofstream out(path, std::ios::binary);
    out << "{\"schema\": \"adrc.scenario/1\", \"description\": " << Nested(100000) << "}";
  }
  try {
    LoadScenarioFile(path.string());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.json:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nesting deeper than 64 levels"), std::string::npos);
  }
}

TEST(JsonReaderTest, MessagesQuoteABoundedPartOfADeepOrLongValue) {
  // Built in memory (the parser would refuse it): 100,000 levels, dumped only in part.
  nlohmann::json deep = nlohmann::json::array();
  for (int i = 0; i < 100000; ++i) {
    nlohmann::json outer = nlohmann::json::array();
    outer.push_back(std::move(deep));
    deep = std::move(outer);
  }
  const std::string quoted = FormatJsonForMessage(deep);
  EXPECT_EQ(quoted, std::string(57, '[') + "...");
  const std::string long_string = FormatJsonForMessage(std::string(1 << 20, 'x'));
  EXPECT_EQ(long_string, "\"" + std::string(56, 'x') + "...");
  EXPECT_EQ(FormatJsonForMessage(nlohmann::json::parse(R"({"a":[1,2],"b":"c"})")),
            R"({"a":[1,2],"b":"c"})");
}

TEST(JsonReaderTest, DevicesDirectoriesAndFifosAreRefusedBeforeReading) {
  EXPECT_EQ(ReadError("/dev/zero"),
            "/dev/zero: cannot read scenario file: not a regular file (a character device)");
  TempDir dir;
  EXPECT_EQ(ReadError(dir.path()), dir.path().string() +
                                       ": cannot read scenario file: not a regular file (a "
                                       "directory)");
  const fs::path fifo = dir / "fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(ReadError(fifo),
            fifo.string() + ": cannot read scenario file: not a regular file (a FIFO)");
}

TEST(JsonReaderTest, OversizeFileIsRefusedAndASymlinkToARegularFileReads) {
  TempDir dir;
  const fs::path big = dir / "big.json";
  std::ofstream(big).put('{');
  fs::resize_file(big, kMaxJsonFileBytes + 1);  // sparse: no disk used
  EXPECT_EQ(ReadError(big), big.string() +
                                ": cannot read scenario file: 67108865 bytes, more than the "
                                "limit of 67108864 bytes");
  const fs::path small = dir / "small.json", link = dir / "link.json";
  std::ofstream(small) << "{}";
  EXPECT_EQ(
      ReadError(small, 1),
      small.string() + ": cannot read scenario file: 2 bytes, more than the limit of 1 bytes");
  fs::create_symlink(small, link);
  EXPECT_EQ(ReadTextFile(link), "{}");
}

}  // namespace
}  // namespace adrc
