#include "src/common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

namespace adrc {

namespace {

[[noreturn]] void ThrowErrno(int err, const std::string& what) {
  throw std::system_error(err, std::generic_category(), what);
}

// Makes temporary names unique among the threads of one process (the pid covers processes).
std::atomic<unsigned long> temp_counter{0};

}  // namespace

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
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    const std::string name = "." + path_.filename().string() + ".tmp." +
                             std::to_string(::getpid()) + "." + std::to_string(temp_counter++);
    temp_path_ = dir.empty() ? std::filesystem::path(name) : dir / name;
    fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int err = errno;
    ThrowErrno(err, "cannot write '" + path_.string() + "': cannot create temporary file '" +
                        temp_path_.string() + "'");
  }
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
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
  }
}

void AtomicFileWriter::Commit() {
  if (committed_ || !buf_) {
    ThrowErrno(EINVAL, "cannot write '" + path_.string() + "': already committed or failed");
  }
  const std::string what = "cannot write '" + path_.string() + "'";
  auto fail = [&](int err, const std::string& detail) {
    Discard();
    ThrowErrno(err, what + ": " + detail);
  };
  stream_->flush();
  if (!buf_->Flush()) fail(buf_->error(), "write to '" + temp_path_.string() + "' failed");
  if (!*stream_) fail(EIO, "stream error while writing '" + temp_path_.string() + "'");
  if (::fsync(buf_->fd()) != 0) fail(errno, "fsync of '" + temp_path_.string() + "' failed");
  if (const int err = buf_->Close(); err != 0) {
    fail(err, "close of '" + temp_path_.string() + "' failed");
  }
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    fail(errno, "rename of '" + temp_path_.string() + "' over the target failed");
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

}  // namespace adrc
