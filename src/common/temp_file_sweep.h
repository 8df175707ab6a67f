#pragma once
// Removing the temporary files (".<name>.tmp.<pid>.<n>", atomic_file.h) that killed processes
// left behind: a SIGKILL, a crash or a power cut leaves them (a trace's is ~60 MB).
//
// A temporary file is stale when the process that wrote it is gone:
//   - no process has its pid (kill(pid, 0) fails with ESRCH), or
//   - the process that has its pid now started more than 2 s after the file was last modified
//     (the pid was reused: a writer's temporary file is modified only after its writer started;
//     start time from /proc/<pid>/stat and /proc/stat's btime). This also covers a file left
//     by an earlier process with this process's own pid (containers reuse small pids).
// A live writer's file is never removed. Only regular files (not symbolic links) whose names
// have exactly that form are considered. Limitation: a directory shared between machines (NFS)
// can hold a live temporary file of another machine's process whose pid is unused here; its
// writer then fails with an error when it renames (no file is left half-written).

#include <cstddef>
#include <filesystem>

namespace adrc {

/// Removes the stale temporary files directly in `dir` (not below it); returns how many.
/// Best effort: never throws (an unreadable directory removes nothing).
std::size_t RemoveStaleTemporaryFiles(const std::filesystem::path& dir) noexcept;

/// RemoveStaleTemporaryFiles(dir) the first time this process asks for `dir` (as spelled);
/// AtomicFileWriter calls it before it creates a temporary file there. Thread-safe.
void SweepStaleTemporaryFilesOnce(const std::filesystem::path& dir) noexcept;

}  // namespace adrc
