#include "src/common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include "src/common/temp_file_sweep.h"

namespace adrc {

namespace {

[[noreturn]] void ThrowErrno(int err, const std::string& what) {
  throw std::system_error(err, std::generic_category(), what);
}

// Makes temporary names unique among the threads of one process (the pid covers processes).
std::atomic<unsigned long> temp_counter{0};

// The open temporary files, for RemoveOpenTemporaryFiles. A slot is free (0), being filled (1),
// registered (2) or taken by the signal handler (3); the path is copied into the slot, so the
// handler never reads memory a writer frees. Longer paths, or more open writers than slots, are
// not registered (the next run's sweep removes what a kill leaves of them).
constexpr int kSlots = 64;
constexpr std::size_t kSlotPath = 1024;
struct TempSlot {
  std::atomic<int> state{0};
  char path[kSlotPath];
};
TempSlot temp_slots[kSlots];

int RegisterTemp(const std::string& path) {
  if (path.size() >= kSlotPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!temp_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(temp_slots[i].path, path.c_str(), path.size() + 1);
    temp_slots[i].state.store(2);
    return i;
  }
  return -1;
}

void UnregisterTemp(int* slot) {
  if (*slot < 0) return;
  int expected = 2;  // 3: the handler has it (the process is ending); leave it
  temp_slots[*slot].state.compare_exchange_strong(expected, 0);
  *slot = -1;
}

bool AllDigits(std::string_view s) {
  if (s.empty() || s.size() > 18) return false;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

}  // namespace

std::string TemporaryFileName(std::string_view target_name, long pid, unsigned long n) {
  std::string name = ".";
  name.append(target_name).append(".tmp.").append(std::to_string(pid));
  return name.append(".").append(std::to_string(n));
}

bool ParseTemporaryFileName(std::string_view name, long* pid) {
  // "." name ".tmp." pid "." n, with a name of at least one character.
  const std::size_t last_dot = name.rfind('.');
  if (last_dot == std::string_view::npos || last_dot == 0) return false;
  const std::size_t pid_dot = name.rfind('.', last_dot - 1);
  if (pid_dot == std::string_view::npos) return false;
  const std::string_view head = name.substr(0, pid_dot);  // "." name ".tmp"
  const std::string_view pid_text = name.substr(pid_dot + 1, last_dot - pid_dot - 1);
  if (head.size() < 6 || head.front() != '.' || head.substr(head.size() - 4) != ".tmp" ||
      !AllDigits(pid_text) || !AllDigits(name.substr(last_dot + 1))) {
    return false;
  }
  *pid = std::stol(std::string(pid_text));
  return true;
}

void RemoveOpenTemporaryFiles() noexcept {
  for (TempSlot& slot : temp_slots) {
    int expected = 2;
    if (slot.state.compare_exchange_strong(expected, 3)) ::unlink(slot.path);
  }
}

/// A std::streambuf over a POSIX file descriptor, with its own buffer. Remembers the first
/// write error (errno) instead of throwing from inside the stream.
class AtomicFileWriter::FdBuf : public std::streambuf {
 public:
  explicit FdBuf(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  ~FdBuf() override { Close(); }

  int fd() const { return fd_; }
  int error() const { return error_; }

  /// Writes out the buffer; false (and error() set) on failure.
  bool Flush() {
    const char* p = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        break;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }

  /// Closes the descriptor; returns the errno of close() or 0.
  int Close() {
    if (fd_ < 0) return 0;
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc == 0 ? 0 : errno;
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!Flush()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override { return Flush() ? 0 : -1; }

 private:
  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path) : path_(std::move(path)) {
  if (path_.empty() || !path_.has_filename()) {
    ThrowErrno(EINVAL, "cannot write '" + path_.string() + "': not a file path");
  }
  const std::filesystem::path dir = path_.parent_path();
  if (!dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
      throw std::system_error(ec, "cannot write '" + path_.string() +
                                      "': cannot create directory '" + dir.string() + "'");
    }
  }
  SweepStaleTemporaryFilesOnce(dir.empty() ? std::filesystem::path(".") : dir);
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    const std::string name =
        TemporaryFileName(path_.filename().string(), ::getpid(), temp_counter++);
    temp_path_ = dir.empty() ? std::filesystem::path(name) : dir / name;
    fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int err = errno;
    ThrowErrno(err, "cannot write '" + path_.string() + "': cannot create temporary file '" +
                        temp_path_.string() + "'");
  }
  registry_slot_ = RegisterTemp(temp_path_.string());
  buf_ = std::make_unique<FdBuf>(fd);
  stream_ = std::make_unique<std::ostream>(buf_.get());
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) Discard();
}

std::ostream& AtomicFileWriter::stream() { return *stream_; }

void AtomicFileWriter::Discard() noexcept {
  if (stream_) stream_->rdbuf(nullptr);  // later writes just set badbit
  if (buf_) {
    buf_->Close();
    buf_.reset();
  }
  if (!temp_path_.empty()) {
    UnregisterTemp(&registry_slot_);
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
  }
}

void AtomicFileWriter::HandOver() {
  if (committed_ || !buf_ || handed_over_) {
    ThrowErrno(EINVAL, "cannot write '" + path_.string() + "': already handed over or committed");
  }
  if (const int err = buf_->Close(); err != 0) {
    Discard();
    ThrowErrno(err, "cannot write '" + path_.string() + "': close of '" + temp_path_.string() +
                        "' failed");
  }
  handed_over_ = true;
}

void AtomicFileWriter::Fail(int err, const std::string& detail) {
  Discard();
  ThrowErrno(err, "cannot write '" + path_.string() + "': " + detail);
}

void AtomicFileWriter::Sync() {
  if (committed_ || synced_ || !buf_) {
    ThrowErrno(EINVAL, "cannot write '" + path_.string() + "': already synced or failed");
  }
  if (handed_over_) {
    // Written by another program: reopen to make its content durable.
    const int fd = ::open(temp_path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) Fail(errno, "cannot open '" + temp_path_.string() + "'");
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0) Fail(err, "fsync of '" + temp_path_.string() + "' failed");
  } else {
    stream_->flush();
    if (!buf_->Flush()) Fail(buf_->error(), "write to '" + temp_path_.string() + "' failed");
    if (!*stream_) Fail(EIO, "stream error while writing '" + temp_path_.string() + "'");
    if (::fsync(buf_->fd()) != 0) Fail(errno, "fsync of '" + temp_path_.string() + "' failed");
    if (const int err = buf_->Close(); err != 0) {
      Fail(err, "close of '" + temp_path_.string() + "' failed");
    }
  }
  synced_ = true;
}

void AtomicFileWriter::Commit() {
  if (committed_ || !buf_) {
    ThrowErrno(EINVAL, "cannot write '" + path_.string() + "': already committed or failed");
  }
  if (!synced_) Sync();
  UnregisterTemp(&registry_slot_);
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    Fail(errno, "rename of '" + temp_path_.string() + "' over the target failed");
  }
  committed_ = true;
  temp_path_.clear();
  stream_->rdbuf(nullptr);
  buf_.reset();
  // Make the rename itself durable (best effort: some file systems refuse fsync on a directory).
  const std::filesystem::path dir = path_.parent_path().empty() ? "." : path_.parent_path();
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  AtomicFileWriter writer(path);
  writer.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  writer.Commit();
}

void WriteFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::unique_ptr<AtomicFileWriter>> writers;
  for (const auto& [path, contents] : files) {
    writers.push_back(std::make_unique<AtomicFileWriter>(path));
    writers.back()->stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  }
  for (const auto& w : writers) w->Sync();
  for (const auto& w : writers) w->Commit();
}

}  // namespace adrc
