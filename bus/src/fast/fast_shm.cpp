#include "fast_shm.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace swarmsim::bus::detail::fast {

namespace {
namespace fs = std::filesystem;

// True if nobody holds `lock` (it could be locked exclusively here, and was released at once).
bool unheld(const fs::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // releases the lock taken
  return free;
}
}  // namespace

std::size_t remove_unused_shm(const fs::path& dir, std::chrono::seconds min_age) {
  static const std::regex lock_name("^(fastrtps_(?:[0-9a-z]{16}|port[0-9]{1,5}))_(el|sl)$");
  std::map<std::string, std::vector<fs::path>> locks;  // base name -> its lock files
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::smatch m;
    const std::string name = it->path().filename().string();
    if (std::regex_match(name, m, lock_name)) locks[m[1]].push_back(it->path());
  }
  const std::time_t now = std::time(nullptr);
  std::size_t removed = 0;
  for (const auto& [base, files] : locks) {
    bool unused = true;
    for (const fs::path& f : files) {
      struct stat st {};
      unused = unused && ::lstat(f.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid() &&
               now - st.st_mtime >= min_age.count() && unheld(f);
    }
    if (!unused) continue;
    for (const fs::path& f : files) ::unlink(f.c_str());
    ::unlink((dir / base).c_str());
    if (base.rfind("fastrtps_port", 0) == 0) ::unlink((dir / ("sem." + base + "_mutex")).c_str());
    ++removed;
  }
  return removed;
}

}  // namespace swarmsim::bus::detail::fast
