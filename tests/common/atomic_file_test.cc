#include "src/common/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "src/common/temp_file_sweep.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("adrc_atomic_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_ / "locked", fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }

  static std::string Read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
  }
  static void Write(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
  }
  // The names in `dir`, sorted.
  static std::vector<std::string> Names(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, CreatesParentDirectoriesAndWrites) {
  const fs::path target = dir_ / "a" / "b" / "out.json";
  WriteFileAtomically(target, "{\"x\": 1}\n");
  EXPECT_EQ(Read(target), "{\"x\": 1}\n");
  EXPECT_EQ(Names(target.parent_path()), std::vector<std::string>{"out.json"});
}

TEST_F(AtomicFileTest, ReplacesTheTargetAndLeavesNoTemporaryFiles) {
  const fs::path target = dir_ / "result.json";
  Write(target, "old content that is longer than the new one\n");
  WriteFileAtomically(target, "new\n");
  EXPECT_EQ(Read(target), "new\n");
  WriteFileAtomically(target, "");  // empty content is fine
  EXPECT_EQ(Read(target), "");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"result.json"});
}

TEST_F(AtomicFileTest, StreamingWriterOnlyChangesTheTargetOnCommit) {
  const fs::path target = dir_ / "trace.csv";
  Write(target, "old\n");
  std::string expected = "t,x\n";
  {
    AtomicFileWriter writer(target);
    EXPECT_TRUE(fs::exists(writer.temp_path()));
    EXPECT_EQ(writer.temp_path().parent_path(), target.parent_path());
    writer.stream() << "t,x\n";
    for (int k = 0; k < 200000; ++k) {  // several MB, past the buffer many times
      writer.stream() << k << "," << 0.5 * k << "\n";
      if (k < 3) expected += std::to_string(k) + "," + (k == 0 ? "0" : k == 1 ? "0.5" : "1") + "\n";
    }
    EXPECT_EQ(Read(target), "old\n");  // not yet
    writer.Commit();
    EXPECT_TRUE(writer.committed());
    EXPECT_FALSE(fs::exists(writer.temp_path()));
  }
  const std::string content = Read(target);
  EXPECT_EQ(content.substr(0, expected.size()), expected);
  EXPECT_NE(content.find("\n199999,99999.5\n"), std::string::npos);
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"trace.csv"});
}

TEST_F(AtomicFileTest, UncommittedWriterRemovesItsTemporaryFile) {
  const fs::path target = dir_ / "trace.csv";
  Write(target, "old\n");
  try {
    AtomicFileWriter writer(target);
    writer.stream() << "partial row,";
    throw std::runtime_error("simulated failure mid-write");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Read(target), "old\n");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"trace.csv"});
}

TEST_F(AtomicFileTest, TwoWritersForTheSameTargetUseDifferentTemporaryFiles) {
  const fs::path target = dir_ / "x.txt";
  AtomicFileWriter a(target), b(target);
  EXPECT_NE(a.temp_path(), b.temp_path());
  a.stream() << "a";
  b.stream() << "b";
  a.Commit();
  b.Commit();
  EXPECT_EQ(Read(target), "b");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"x.txt"});
}

TEST_F(AtomicFileTest, UnwritableDirectoryLeavesTheOldFileIntact) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const fs::path locked = dir_ / "locked";
  fs::create_directories(locked);
  const fs::path target = locked / "result.json";
  Write(target, "old\n");
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  try {
    WriteFileAtomically(target, "new\n");
    FAIL() << "no error";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_EQ(Read(target), "old\n");
  EXPECT_EQ(Names(locked), std::vector<std::string>{"result.json"});
}

// The same guarantee, provoked in a way that also fails for root: the temporary name (the
// target's name plus a suffix) is longer than the file system allows.
TEST_F(AtomicFileTest, FailureToCreateTheTemporaryFileLeavesTheOldFileIntact) {
  const fs::path target = dir_ / std::string(250, 'n');
  Write(target, "old\n");
  ASSERT_EQ(Read(target), "old\n");
  try {
    WriteFileAtomically(target, "new\n");
    FAIL() << "no error";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENAMETOOLONG)), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(Read(target), "old\n");
  EXPECT_EQ(Names(dir_).size(), 1u);
}

TEST_F(AtomicFileTest, FailedRenameRemovesTheTemporaryFile) {
  // A non-empty directory cannot be replaced by a file.
  const fs::path target = dir_ / "occupied";
  fs::create_directories(target / "inside");
  try {
    WriteFileAtomically(target, "new\n");
    FAIL() << "no error";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rename"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"occupied"});
}

TEST_F(AtomicFileTest, ParentThatIsAFileIsReportedWithThePath) {
  Write(dir_ / "plain", "x");
  const fs::path target = dir_ / "plain" / "sub" / "out.txt";
  try {
    WriteFileAtomically(target, "new\n");
    FAIL() << "no error";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(Read(dir_ / "plain"), "x");
}

// A set of files is all or nothing while writing: here the last one cannot be created (its
// parent is a file), and the first two keep their old content with no temporaries left.
TEST_F(AtomicFileTest, FilesWrittenTogetherChangeNoneWhenOneCannotBeWritten) {
  Write(dir_ / "a.fis", "old a");
  Write(dir_ / "b.fis", "old b");
  Write(dir_ / "plain", "x");
  const std::vector<std::pair<fs::path, std::string>> files = {
      {dir_ / "a.fis", "new a"}, {dir_ / "b.fis", "new b"}, {dir_ / "plain" / "c.fis", "new c"}};
  EXPECT_THROW(WriteFilesAtomically(files), std::system_error);
  EXPECT_EQ(Read(dir_ / "a.fis"), "old a");
  EXPECT_EQ(Read(dir_ / "b.fis"), "old b");
  EXPECT_EQ(Names(dir_), (std::vector<std::string>{"a.fis", "b.fis", "plain"}));

  const std::vector<std::pair<fs::path, std::string>> good = {{dir_ / "a.fis", "new a"},
                                                              {dir_ / "b.fis", "new b"}};
  WriteFilesAtomically(good);
  EXPECT_EQ(Read(dir_ / "a.fis"), "new a");
  EXPECT_EQ(Read(dir_ / "b.fis"), "new b");
  EXPECT_EQ(Names(dir_), (std::vector<std::string>{"a.fis", "b.fis", "plain"}));
}

TEST_F(AtomicFileTest, SyncThenCommitRenamesAndSyncTwiceIsAnError) {
  AtomicFileWriter w(dir_ / "two.txt");
  w.stream() << "2";
  w.Sync();
  EXPECT_FALSE(fs::exists(dir_ / "two.txt"));  // durable in the temporary, not yet renamed
  EXPECT_THROW(w.Sync(), std::system_error);
  w.Commit();
  EXPECT_EQ(Read(dir_ / "two.txt"), "2");
}

TEST_F(AtomicFileTest, CommitTwiceIsAnError) {
  AtomicFileWriter w(dir_ / "once.txt");
  w.stream() << "1";
  w.Commit();
  EXPECT_THROW(w.Commit(), std::system_error);
  EXPECT_EQ(Read(dir_ / "once.txt"), "1");
}

TEST(TemporaryFileNameTest, RoundTripsAndRejectsOtherNames) {
  EXPECT_EQ(TemporaryFileName("trace.csv", 4242, 7), ".trace.csv.tmp.4242.7");
  long pid = 0;
  EXPECT_TRUE(ParseTemporaryFileName(".trace.csv.tmp.4242.7", &pid));
  EXPECT_EQ(pid, 4242);
  EXPECT_TRUE(ParseTemporaryFileName(".a.tmp.1.0", &pid));
  EXPECT_EQ(pid, 1);
  for (const char* other : {"trace.csv", ".tmp.1.2", "..tmp.1.2", ".a.tmp.x.2", ".a.tmp.1.",
                            ".a.tmp..2", ".a.tmp.1.2x", "a.tmp.1.2", ".a.tm.1.2", ".a.tmp.1"}) {
    EXPECT_FALSE(ParseTemporaryFileName(other, &pid)) << other;
  }
}

// A pid that no process has: a child that has exited and been reaped.
long DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

void SetModifiedSecondsAgo(const fs::path& p, int seconds) {
  fs::last_write_time(p, fs::file_time_type::clock::now() - std::chrono::seconds(seconds));
}

TEST_F(AtomicFileTest, StaleTemporaryFilesOfDeadProcessesAreRemoved) {
  const long dead = DeadPid();
  const long self = ::getpid();
  const std::string dead_temp = TemporaryFileName("trace.csv", dead, 3);
  const std::string own_old = TemporaryFileName("result.json", self, 900);    // pid reused
  const std::string own_fresh = TemporaryFileName("result.json", self, 901);  // a live writer's
  const std::string init_fresh = TemporaryFileName("x.csv", 1, 0);            // pid 1 is alive
  for (const std::string& name : {dead_temp, own_old, own_fresh, init_fresh}) {
    Write(dir_ / name, "partial");
  }
  SetModifiedSecondsAgo(dir_ / own_old, 3600);  // before this process started
  Write(dir_ / ".notes.tmp", "not ours");       // other names stay
  Write(dir_ / ".a.tmp.x.1", "not ours");
  fs::create_directories(dir_ / TemporaryFileName("dir", dead, 0));  // not a regular file
  fs::create_symlink("/nonexistent", dir_ / TemporaryFileName("link", dead, 0));

  EXPECT_EQ(RemoveStaleTemporaryFiles(dir_), 2u);
  const std::vector<std::string> names = Names(dir_);
  for (const std::string& gone : {dead_temp, own_old}) {
    EXPECT_EQ(std::count(names.begin(), names.end(), gone), 0) << gone;
  }
  for (const std::string& kept :
       {own_fresh, init_fresh, std::string(".notes.tmp"), std::string(".a.tmp.x.1"),
        TemporaryFileName("dir", dead, 0), TemporaryFileName("link", dead, 0)}) {
    EXPECT_EQ(std::count(names.begin(), names.end(), kept), 1) << kept;
  }
  EXPECT_EQ(RemoveStaleTemporaryFiles(dir_ / "missing"), 0u);  // best effort, no throw
}

TEST_F(AtomicFileTest, TheFirstWriterInADirectoryRemovesStaleTemporaryFiles) {
  const fs::path sub = dir_ / "out";
  fs::create_directories(sub);
  const std::string stale = TemporaryFileName("trace.csv", DeadPid(), 0);
  Write(sub / stale, std::string(100000, 'x'));
  WriteFileAtomically(sub / "result.json", "{}\n");
  EXPECT_EQ(Names(sub), std::vector<std::string>{"result.json"});
}

TEST_F(AtomicFileTest, OpenTemporaryFilesAreRemovedForASignalHandler) {
  const fs::path target = dir_ / "trace.csv";
  Write(target, "old\n");
  AtomicFileWriter writer(target);
  writer.stream() << "partial";
  ASSERT_TRUE(fs::exists(writer.temp_path()));
  RemoveOpenTemporaryFiles();
  EXPECT_FALSE(fs::exists(writer.temp_path()));
  EXPECT_THROW(writer.Commit(), std::system_error);  // nothing left to rename
  EXPECT_EQ(Read(target), "old\n");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"trace.csv"});
}

TEST_F(AtomicFileTest, HandedOverFileIsRenamedOnCommitOrRemoved) {
  const fs::path target = dir_ / "figure.svg";
  {
    AtomicFileWriter writer(target);
    writer.HandOver();
    Write(writer.temp_path(), "<svg></svg>\n");  // as another program would
    EXPECT_FALSE(fs::exists(target));
    writer.Commit();
  }
  EXPECT_EQ(Read(target), "<svg></svg>\n");
  {
    AtomicFileWriter writer(target);
    writer.HandOver();
    Write(writer.temp_path(), "<svg>");  // not committed: discarded
  }
  EXPECT_EQ(Read(target), "<svg></svg>\n");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"figure.svg"});
}

}  // namespace
}  // namespace adrc
