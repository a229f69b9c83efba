#include "swarmsim/dds/machine_cost.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace swarmsim::dds {

namespace {

constexpr std::size_t kBytes = 150;

[[noreturn]] void fail(const char* what) {
  throw std::runtime_error(std::string("measuring the loopback datagram: ") + what + ": " + std::strerror(errno));
}

// A UDP socket bound to an ephemeral port of 127.0.0.1, with a receive timeout; addr is set to it.
int bound_socket(sockaddr_in& addr) {
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (s < 0) fail("socket");
  addr = {};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  const timeval timeout{2, 0};  // a datagram lost on loopback must not hang the check
  if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(s, reinterpret_cast<sockaddr*>(&addr), &len) != 0 ||
      ::setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout) != 0) {
    const int err = errno;
    ::close(s);
    errno = err;
    fail("bind");
  }
  return s;
}

double cpu_s(const rusage& r) {
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

bool send_to(int s, const sockaddr_in& to, const char* buf) {
  return ::sendto(s, buf, kBytes, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) == ssize_t(kBytes);
}

}  // namespace

double measure_datagram_cpu_us(int round_trips) {
  sockaddr_in ping_addr{}, pong_addr{};
  const int ping = bound_socket(ping_addr);
  const int pong = bound_socket(pong_addr);
  const pid_t child = ::fork();
  if (child < 0) fail("fork");
  if (child == 0) {  // pong: answers every datagram; only async-signal-safe calls here
    char buf[kBytes] = {};
    for (int i = 0; i < round_trips; ++i)
      if (::recv(pong, buf, kBytes, 0) < 0 || !send_to(pong, ping_addr, buf)) ::_exit(1);
    ::_exit(0);
  }
  ::close(pong);
  char buf[kBytes] = {};
  rusage self0{}, self1{}, pong_usage{};
  ::getrusage(RUSAGE_THREAD, &self0);
  bool ok = true;
  for (int i = 0; i < round_trips && ok; ++i) ok = send_to(ping, pong_addr, buf) && ::recv(ping, buf, kBytes, 0) >= 0;
  ::getrusage(RUSAGE_THREAD, &self1);
  ::close(ping);
  if (!ok) ::kill(child, SIGKILL);
  int status = 0;
  pid_t waited = -1;
  do waited = ::wait4(child, &status, 0, &pong_usage);
  while (waited < 0 && errno == EINTR);
  if (!ok || waited != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    errno = ETIMEDOUT;
    fail("a datagram was not answered within 2 s");
  }
  return 1e6 * (cpu_s(self1) - cpu_s(self0) + cpu_s(pong_usage)) / (2.0 * round_trips);
}

double usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  double cores = ::sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : ::sysconf(_SC_NPROCESSORS_ONLN);
  std::ifstream max_f("/sys/fs/cgroup/cpu.max");  // "QUOTA PERIOD" or "max PERIOD"
  std::string quota;
  double period = 0;
  if (max_f >> quota >> period && quota != "max" && period > 0) {
    try {
      cores = std::min(cores, std::stod(quota) / period);
    } catch (const std::exception&) {
    }
  }
  return std::max(cores, 1.0);
}

}  // namespace swarmsim::dds
