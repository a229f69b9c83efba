#include "swarmsim/sim/results_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <random>
#include <stdexcept>

namespace swarmsim::sim {

namespace fs = std::filesystem;

namespace {
// ".NAME.partial-...": a staging directory of ResultsDir.
bool is_results_staging(const std::string& name) {
  return name.size() > 1 && name[0] == '.' && name.find(".partial-") != std::string::npos;
}
}  // namespace

LockedDir::LockedDir(const fs::path& templ, mode_t mode) {
  std::string name = templ.string();
  if (name.size() < 6 || name.compare(name.size() - 6, 6, "XXXXXX") != 0)
    throw std::logic_error("LockedDir: '" + name + "' does not end in XXXXXX");
  static constexpr char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device rng;
  for (int attempt = 0;; ++attempt) {  // as mkdtemp, with the caller's mode (under the umask)
    for (std::size_t i = name.size() - 6; i < name.size(); ++i) name[i] = kChars[rng() % (sizeof kChars - 1)];
    if (::mkdir(name.c_str(), mode) == 0) break;
    if (errno != EEXIST || attempt == 100) throw std::runtime_error("cannot create '" + name + "': " + std::strerror(errno));
  }
  path_ = name;
  fd_ = ::open(path_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0 || ::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (fd_ >= 0) ::close(fd_);
    ::rmdir(path_.c_str());
    throw std::runtime_error("cannot lock '" + path_.string() + "': " + std::strerror(err));
  }
}

LockedDir::~LockedDir() { ::close(fd_); }

void remove_abandoned_dirs(const fs::path& parent, const std::function<bool(const std::string&)>& is_staging) {
  std::error_code ec;
  const std::time_t now = std::time(nullptr);
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    struct stat st {};
    if (!is_staging(it->path().filename().string()) || ::lstat(it->path().c_str(), &st) != 0 || !S_ISDIR(st.st_mode) ||
        st.st_uid != ::geteuid() || now - st.st_mtime < kAbandonedAfterS)
      continue;
    const int fd = ::open(it->path().c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {  // nobody holds it: its owner is gone
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
    ::close(fd);
  }
}

ResultsDir::ResultsDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (fs::exists(final_)) throw std::runtime_error("results directory '" + final_.string() + "' already exists");
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create '" + parent.string() + "': " + ec.message());
  remove_abandoned_dirs(parent, is_results_staging);
  staging_ = std::make_unique<LockedDir>(
      parent / ("." + final_.filename().string() + ".partial-" + std::to_string(::getpid()) + ".XXXXXX"), 0777);
}

ResultsDir::~ResultsDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_->path(), ec);
  }
}

void ResultsDir::write(const std::string& name, const std::string& content) {
  write(name, [&](const std::function<void(std::string_view)>& out) { out(content); });
}

void ResultsDir::write(const std::string& name,
                       const std::function<void(const std::function<void(std::string_view)>&)>& produce) {
  const fs::path p = staging_->path() / name;
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write '" + p.string() + "': " + std::strerror(errno));
  std::string buffer;  // pieces gathered into writes of about 1 MB
  auto flush = [&] {
    std::size_t done = 0;
    while (done < buffer.size()) {
      const ssize_t w = ::write(fd, buffer.data() + done, buffer.size() - done);
      if (w < 0) {
        if (errno == EINTR) continue;
        const int err = errno;
        ::close(fd);
        throw std::runtime_error("cannot write '" + p.string() + "': " + std::strerror(err));
      }
      done += static_cast<std::size_t>(w);
    }
    buffer.clear();
  };
  produce([&](std::string_view piece) {
    if (buffer.size() + piece.size() > (1u << 20) && !buffer.empty()) flush();
    if (piece.size() > (1u << 20)) {
      buffer.assign(piece);
      flush();
    } else {
      buffer.append(piece);
    }
  });
  flush();
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw std::runtime_error("cannot flush '" + p.string() + "': " + std::strerror(errno));
}

void ResultsDir::commit() {
  std::error_code ec;
  fs::rename(staging_->path(), final_, ec);
  if (ec) throw std::runtime_error("cannot move results into '" + final_.string() + "': " + ec.message());
  committed_ = true;
}

std::string make_run_id(const std::string& scenario_name, const std::string& backend) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%S", &tm);
  return scenario_name + "-" + backend + "-" + stamp + "-" + std::to_string(::getpid());
}

}  // namespace swarmsim::sim
