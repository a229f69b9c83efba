#include "streamed_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace swarmsim::sim {

namespace {
[[noreturn]] void fail(const char* what, const std::filesystem::path& p, int err) {
  throw std::runtime_error(std::string(what) + " '" + p.string() + "': " + std::strerror(err));
}
}  // namespace

StreamedFile::StreamedFile(std::filesystem::path file) : file_(std::move(file)) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot create", file_, errno);
}

StreamedFile::~StreamedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void StreamedFile::write(std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) fail("cannot write", file_, errno);
    done += static_cast<std::size_t>(w);
  }
}

void StreamedFile::finish() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("cannot flush", file_, err);
  }
  if (::close(fd) != 0) fail("cannot close", file_, errno);
}

}  // namespace swarmsim::sim
