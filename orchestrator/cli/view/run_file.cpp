#include "run_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

namespace swarmsim::cli {

namespace {

[[noreturn]] void fail(const std::filesystem::path& p, const std::string& why) {
  throw RunDataError(fmt::format("{}: {}", p.string(), why));
}

}  // namespace

bool RunFile::present(const std::filesystem::path& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

RunFile::RunFile(const std::filesystem::path& path, std::size_t max_bytes) : path_(path), max_bytes_(max_bytes) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) fail(path, errno == ENOENT ? "no such file" : std::string("cannot be read: ") + std::strerror(errno));
  if (S_ISLNK(st.st_mode)) fail(path, "is a symbolic link; a run's files are read only as regular files of the directory itself");
  // O_NOFOLLOW: a link swapped in after the check is refused too; O_NONBLOCK: a FIFO never blocks the open.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) fail(path, std::string("cannot be read: ") + std::strerror(errno));
  if (::fstat(fd_, &st) != 0) {
    ::close(fd_);
    fail(path, std::string("cannot be read: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd_);
    fail(path, S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file (a FIFO, device or socket is never read)");
  }
  if (max_bytes_ > 0 && static_cast<std::size_t>(st.st_size) > max_bytes_) {
    ::close(fd_);
    fail(path, fmt::format("{} bytes; swarm view and swarm export read at most {} MiB of it", st.st_size, max_bytes_ >> 20));
  }
}

RunFile::~RunFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool RunFile::fill() {
  if (eof_) return false;
  if (pos_ > 0) {
    buf_.erase(0, pos_);
    pos_ = 0;
  }
  const std::size_t old = buf_.size();
  buf_.resize(old + (std::size_t{1} << 16));
  ssize_t n;
  do n = ::read(fd_, buf_.data() + old, buf_.size() - old);
  while (n < 0 && errno == EINTR);
  if (n < 0) fail(path_, std::string("cannot be read: ") + std::strerror(errno));
  buf_.resize(old + static_cast<std::size_t>(n));
  if (n == 0) eof_ = true;
  return n > 0;
}

std::string RunFile::read_all() {
  std::string out;
  while (fill()) {
    if (max_bytes_ > 0 && buf_.size() > max_bytes_)
      fail(path_, fmt::format("grew beyond {} MiB while read", max_bytes_ >> 20));
  }
  out.swap(buf_);
  return out;
}

bool RunFile::next_line(std::string& line) {
  std::size_t scanned = pos_;
  for (;;) {
    const std::size_t nl = buf_.find('\n', scanned);
    if (nl != std::string::npos) {
      line.assign(buf_, pos_, nl - pos_);
      pos_ = nl + 1;
      break;
    }
    scanned = buf_.size();
    if (scanned - pos_ > kMaxRunLineBytes) fail(path_, fmt::format("a line longer than {} MiB", kMaxRunLineBytes >> 20));
    const std::size_t before = pos_;
    if (!fill()) {
      if (buf_.size() == pos_) return false;
      line.assign(buf_, pos_, std::string::npos);
      pos_ = buf_.size();
      break;
    }
    scanned -= before;  // fill() moved the unread part to the front
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

}  // namespace swarmsim::cli
