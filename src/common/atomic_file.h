#pragma once
// Atomic file replacement: readers of `path` see either the old content or the complete new
// content, never a partial file, even if the process dies mid-write.
//
// The content goes to a temporary file in the same directory (".<name>.tmp.<pid>.<n>", created
// with O_EXCL), which is flushed, fsync'ed and then renamed over the target; the directory is
// fsync'ed after the rename (best effort). Parent directories are created as needed. On any
// failure the temporary file is removed, the target is left as it was, and a std::system_error
// is thrown whose what() names the path and the system's reason (strerror).
//
// The new file gets mode 0666 & ~umask (the old file's mode is not carried over).
//
// Killed processes: a temporary file that is still open is registered (without allocation) so
// that a signal handler ending the process can remove it (RemoveOpenTemporaryFiles, see
// src/cli/interrupt.h). A SIGKILL cannot be caught: the first writer of a process in a
// directory removes the temporaries that dead processes left there (temp_file_sweep.h).

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace adrc {

/// The temporary name of a target named `target_name`: ".<target_name>.tmp.<pid>.<n>".
std::string TemporaryFileName(std::string_view target_name, long pid, unsigned long n);

/// Whether `name` has the form of TemporaryFileName (a non-empty target name, decimal pid and
/// counter); if so *pid gets the pid.
bool ParseTemporaryFileName(std::string_view name, long* pid);

/// Unlinks the temporary files of this process's writers that are still open. Async-signal-safe
/// (for a handler that then calls _exit): no allocation, no lock.
void RemoveOpenTemporaryFiles() noexcept;

/// Writes `contents` to `path` atomically (see above). Throws std::system_error.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// Several files that belong together (the channels of one export): every one is written and
/// made durable in its temporary file before the first rename, so a failure while writing
/// (disk full, an unwritable folder) leaves every target as it was; only the renames, which
/// take microseconds, come after. Throws std::system_error.
void WriteFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

/// Streaming variant for large outputs (CSV traces):
///   AtomicFileWriter out(path);
///   out.stream() << header << rows…;
///   out.Commit();   // only now does `path` change
/// If the writer is destroyed without a successful Commit() (an exception, an early return),
/// the temporary file is removed and `path` is untouched.
class AtomicFileWriter {
 public:
  /// Creates the parent directories and the temporary file. Throws std::system_error.
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// The stream to write to (buffered; a write error is reported by Commit()).
  std::ostream& stream();
  /// For content another program writes (gnuplot): closes the temporary file, still empty, so
  /// that the program can write temp_path(); stream() must not be used after this. Commit()
  /// then fsyncs what is at temp_path() and renames it over the target.
  void HandOver();
  /// Flushes, fsyncs and closes the temporary file (the first half of Commit(), for a set of
  /// files made durable before any of them is renamed). Throws std::system_error (and removes
  /// the temporary file) on failure. At most once, before Commit().
  void Sync();
  /// Sync() if not done, then renames the temporary file over the target. Throws
  /// std::system_error (and removes the temporary file) on failure. At most once.
  void Commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temp_path() const { return temp_path_; }
  bool committed() const { return committed_; }

 private:
  class FdBuf;
  void Discard() noexcept;
  /// Discard(), then throws "cannot write '<path>': <detail>" with errno `err`.
  [[noreturn]] void Fail(int err, const std::string& detail);

  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  std::unique_ptr<FdBuf> buf_;
  std::unique_ptr<std::ostream> stream_;
  int registry_slot_ = -1;  // see RemoveOpenTemporaryFiles
  bool handed_over_ = false;
  bool synced_ = false;
  bool committed_ = false;
};

}  // namespace adrc
