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

#include <filesystem>
#include <memory>
#include <ostream>
#include <string_view>

namespace adrc {

/// Writes `contents` to `path` atomically (see above). Throws std::system_error.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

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
  /// Flushes, fsyncs and renames the temporary file over the target. Throws std::system_error
  /// (and removes the temporary file) on failure. At most once.
  void Commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temp_path() const { return temp_path_; }
  bool committed() const { return committed_; }

 private:
  class FdBuf;
  void Discard() noexcept;

  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  std::unique_ptr<FdBuf> buf_;
  std::unique_ptr<std::ostream> stream_;
  bool committed_ = false;
};

}  // namespace adrc
