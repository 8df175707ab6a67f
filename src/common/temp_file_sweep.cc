#include "src/common/temp_file_sweep.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

#include "src/common/atomic_file.h"

namespace adrc {

namespace {

// Seconds since the epoch at which process `pid` started, or -1 if unknown.
double ProcessStartTime(long pid) {
  static const double boot_time = [] {
    std::ifstream stat("/proc/stat");
    std::string key;
    double value = 0;
    while (stat >> key) {
      if (key == "btime" && stat >> value) return value;
      stat.ignore(1 << 20, '\n');
    }
    return -1.0;
  }();
  if (boot_time < 0) return -1;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return -1;
  const std::size_t paren = line.rfind(')');  // the command name may hold spaces
  if (paren == std::string::npos) return -1;
  std::istringstream fields(line.substr(paren + 1));
  std::string field;
  for (int k = 3; k <= 22 && fields >> field; ++k) {  // field 22: starttime, in clock ticks
    if (k == 22) return boot_time + std::stod(field) / static_cast<double>(::sysconf(_SC_CLK_TCK));
  }
  return -1;
}

bool IsStale(long pid, const struct stat& st) {
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return true;
  const double started = ProcessStartTime(pid);
  const double modified =
      static_cast<double>(st.st_mtim.tv_sec) + 1e-9 * static_cast<double>(st.st_mtim.tv_nsec);
  return started > 0 && started > modified + 2.0;
}

}  // namespace

std::size_t RemoveStaleTemporaryFiles(const std::filesystem::path& dir) noexcept {
  std::size_t removed = 0;
  try {
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      long pid = 0;
      if (!ParseTemporaryFileName(it->path().filename().string(), &pid)) continue;
      struct stat st {};
      if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
      if (IsStale(pid, st) && ::unlink(it->path().c_str()) == 0) ++removed;
    }
  } catch (...) {  // best effort (allocation failure)
  }
  return removed;
}

void SweepStaleTemporaryFilesOnce(const std::filesystem::path& dir) noexcept {
  static std::mutex mutex;
  static std::set<std::string> swept;
  try {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!swept.insert(dir.string()).second) return;
    }
    RemoveStaleTemporaryFiles(dir);
  } catch (...) {
  }
}

}  // namespace adrc
