#include "swarmsim/sim/results_dir.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>


#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace swarmsim::sim {

namespace fs = std::filesystem;

namespace {
// The pid of ".NAME.partial-PID", a staging directory; 0 for any other name.
pid_t staging_pid(const std::string& name) {
  const auto at = name.rfind(".partial-");
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at + 9 >= name.size()) return 0;
  const std::string digits = name.substr(at + 9);
  if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
  return static_cast<pid_t>(std::stol(digits));
}
}  // namespace

void remove_abandoned_dirs(const fs::path& parent, const std::function<pid_t(const std::string&)>& pid_of) {
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const pid_t pid = pid_of(it->path().filename().string());
    struct stat st {};
    if (pid <= 0 || pid == ::getpid() || ::lstat(it->path().c_str(), &st) != 0 || !S_ISDIR(st.st_mode) ||
        st.st_uid != ::geteuid())
      continue;
    if (::kill(pid, 0) != 0 && errno == ESRCH) {  // that process is gone
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

ResultsDir::ResultsDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (fs::exists(final_)) throw std::runtime_error("results directory '" + final_.string() + "' already exists");
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create '" + parent.string() + "': " + ec.message());
  remove_abandoned_dirs(parent, staging_pid);
  staging_ = parent / ("." + final_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw std::runtime_error("cannot create '" + staging_.string() + "': " +
                             (ec ? ec.message() : std::string("exists")));
}

ResultsDir::~ResultsDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void ResultsDir::write(const std::string& name, const std::string& content) {
  write(name, [&](const std::function<void(std::string_view)>& out) { out(content); });
}

void ResultsDir::write(const std::string& name,
                       const std::function<void(const std::function<void(std::string_view)>&)>& produce) {
  const fs::path p = staging_ / name;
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
  fs::rename(staging_, final_, ec);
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
