#pragma once
// The memory a new job may still use, for refusing before the work what cannot fit: the kernel's
// MemAvailable (/proc/meminfo: free memory plus the page cache and the reclaimable slabs it can
// give back without swapping), lowered to what the process's cgroup (v2: memory.max −
// memory.current) still allows; sysconf(_SC_AVPHYS_PAGES) · page size where /proc is absent.

#include <cstdint>
#include <optional>
#include <string>

namespace adrc {

struct AvailableMemory {
  std::uint64_t bytes = 0;
  std::string source;  ///< "MemAvailable", "cgroup memory.max" or "sysconf"
};

/// Nothing when no source can be read.
std::optional<AvailableMemory> QueryAvailableMemory();

/// The MemAvailable line of a /proc/meminfo text, in bytes (nothing when absent).
std::optional<std::uint64_t> ParseMemAvailable(const std::string& meminfo);

/// "1.5 GB", "830 MB", "12 kB" (decimal units, 3 significant digits at most).
std::string FormatBytes(std::uint64_t bytes);

}  // namespace adrc
