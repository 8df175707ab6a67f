// The INCOMPLETE marker of an output folder: written before a run's files, removed after the
// last; readers refuse files of a marked folder (or of a folder up to two levels below one).
#include "src/common/output_marker.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "src/common/input_error.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

class OutputMarkerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("adrc_marker_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out" / "points" / "3");
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
  }
  fs::path dir_;
};

TEST_F(OutputMarkerTest, MarkerIsDeterministicAndRemovedOnCompletion) {
  const fs::path out = dir_ / "out";
  MarkOutputIncomplete(out, "adrc simulate");
  const std::string first = Read(out / kIncompleteMarkerName);
  EXPECT_EQ(first.rfind("adrc simulate is writing this folder", 0), 0u) << first;
  MarkOutputIncomplete(out, "adrc simulate");  // again (a rerun): same bytes
  EXPECT_EQ(Read(out / kIncompleteMarkerName), first);
  EXPECT_EQ(first.find(std::to_string(::getpid())), std::string::npos);  // no pid
  MarkOutputComplete(out);
  EXPECT_FALSE(fs::exists(out / kIncompleteMarkerName));
  MarkOutputComplete(out);  // already complete: fine
}

TEST_F(OutputMarkerTest, ReadersRefuseFilesOfAMarkedFolderUpToTwoLevelsBelow) {
  const fs::path out = dir_ / "out";
  const fs::path gains = out / "gains.json", point = out / "points" / "3" / "gains.json";
  EXPECT_NO_THROW(RequireCompleteOutput(gains, "gain-set file"));
  MarkOutputIncomplete(out, "adrc tune");
  EXPECT_EQ(FindIncompleteMarker(gains), out / kIncompleteMarkerName);
  EXPECT_EQ(FindIncompleteMarker(point), out / kIncompleteMarkerName);
  EXPECT_TRUE(FindIncompleteMarker(out / "points" / "3" / "sub" / "deep.json").empty());
  EXPECT_TRUE(FindIncompleteMarker(dir_ / "other.json").empty());
  try {
    RequireCompleteOutput(gains, "gain-set file");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(gains.string() + ": gain-set file in a folder that is incomplete"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find((out / kIncompleteMarkerName).string()), std::string::npos) << what;
  }
  MarkOutputComplete(out);
  EXPECT_NO_THROW(RequireCompleteOutput(point, "gain-set file"));
}

TEST_F(OutputMarkerTest, RelativePathsAreSearchedFromTheWorkingDirectory) {
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_ / "out");
  MarkOutputIncomplete(".", "adrc compare");
  EXPECT_EQ(FindIncompleteMarker("gains.json"), fs::path(".") / kIncompleteMarkerName);
  EXPECT_EQ(FindIncompleteMarker("points/3/gains.json"), fs::path(".") / kIncompleteMarkerName);
  EXPECT_TRUE(FindIncompleteMarker("../other.json").empty());
  fs::current_path(cwd);
}

}  // namespace
}  // namespace adrc
