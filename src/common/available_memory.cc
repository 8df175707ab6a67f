#include "src/common/available_memory.h"

#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace adrc {

namespace {

std::optional<std::string> ReadSmallFile(const char* path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::optional<std::uint64_t> ParseUnsigned(const std::string& text) {
  std::uint64_t v = 0;
  if (std::sscanf(text.c_str(), "%" SCNu64, &v) != 1) return std::nullopt;  // "max": none
  return v;
}

// What the process's cgroup (v2, the process's own group as mounted at /sys/fs/cgroup) still
// allows: memory.max − memory.current; nothing without a limit.
std::optional<std::uint64_t> CgroupHeadroom() {
  const auto max = ReadSmallFile("/sys/fs/cgroup/memory.max");
  const auto current = ReadSmallFile("/sys/fs/cgroup/memory.current");
  if (!max || !current) return std::nullopt;
  const auto m = ParseUnsigned(*max), c = ParseUnsigned(*current);
  if (!m || !c) return std::nullopt;
  return *m > *c ? *m - *c : 0;
}

}  // namespace

std::optional<std::uint64_t> ParseMemAvailable(const std::string& meminfo) {
  const std::size_t at = meminfo.find("MemAvailable:");
  if (at == std::string::npos) return std::nullopt;
  std::uint64_t kib = 0;
  if (std::sscanf(meminfo.c_str() + at, "MemAvailable: %" SCNu64 " kB", &kib) != 1) {
    return std::nullopt;
  }
  return kib * 1024;
}

std::optional<AvailableMemory> QueryAvailableMemory() {
  std::optional<AvailableMemory> out;
  if (const auto meminfo = ReadSmallFile("/proc/meminfo")) {
    if (const auto bytes = ParseMemAvailable(*meminfo))
      out = AvailableMemory{*bytes, "MemAvailable"};
  }
  if (!out) {
    const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) {
      out = AvailableMemory{static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page),
                            "sysconf"};
    }
  }
  if (const auto cgroup = CgroupHeadroom(); cgroup && (!out || *cgroup < out->bytes)) {
    out = AvailableMemory{*cgroup, "cgroup memory.max"};
  }
  return out;
}

std::string FormatBytes(std::uint64_t bytes) {
  static const char* const kUnits[] = {"bytes", "kB", "MB", "GB", "TB"};
  double v = static_cast<double>(bytes);
  int unit = 0;
  while (v >= 1000.0 && unit < 4) {
    v /= 1000.0;
    ++unit;
  }
  char buf[32];
  if (unit == 0) {
    std::snprintf(buf, sizeof buf, "%" PRIu64 " bytes", bytes);
  } else {
    std::snprintf(buf, sizeof buf,
                  v < 10    ? "%.2f %s"
                  : v < 100 ? "%.1f %s"
                            : "%.0f %s",
                  v, kUnits[unit]);
  }
  return buf;
}

}  // namespace adrc
