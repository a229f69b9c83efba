// The operating system's floor under a lockstep tick (docs/DDS.md 8): what one message with a wake-up
// costs on this machine, with no DDS at all. Two processes ping-pong a 150-byte UDP datagram over
// 127.0.0.1, each blocked in recv() until the other's datagram arrives (as a DDS receive thread is);
// CPU: this process's rusage over the loop plus the pong process's from wait4 (not RUSAGE_CHILDREN,
// which after an exec from a shell also holds whatever that shell ran before). From it, the fastest a lockstep tick of N agents could go if every
// cross-process delivery (N^2 + N + 2 per tick, docs/DDS.md 2) cost only this and the cores never idled.
//   bench_loopback_floor [ROUND_TRIPS] [CORES]     (defaults 50000, the online CPUs)
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <string>

namespace {

[[noreturn]] void die(const char* what) {
  std::fprintf(stderr, "bench_loopback_floor: %s: %s\n", what, std::strerror(errno));
  std::exit(1);
}

// A UDP socket bound to an ephemeral port of 127.0.0.1; port is set to it.
int bound_socket(sockaddr_in& addr) {
  const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (s < 0) die("socket");
  addr = {};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) die("bind");
  socklen_t len = sizeof addr;
  if (::getsockname(s, reinterpret_cast<sockaddr*>(&addr), &len) != 0) die("getsockname");
  return s;
}

void send_to(int s, const sockaddr_in& to, const char* buf, std::size_t n) {
  if (::sendto(s, buf, n, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) != static_cast<ssize_t>(n))
    die("sendto");
}

void receive(int s, char* buf, std::size_t n) {
  if (::recv(s, buf, n, 0) < 0) die("recv");
}

double cpu_s(const rusage& r) {
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

long parse_positive(const char* text, const char* what) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < 1) {
    std::fprintf(stderr, "bench_loopback_floor: %s must be a positive integer, got '%s'\n", what, text);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 3) {
    std::fprintf(stderr, "usage: bench_loopback_floor [ROUND_TRIPS] [CORES]\n");
    return 2;
  }
  const long trips = argc > 1 ? parse_positive(argv[1], "ROUND_TRIPS") : 50000;
  const long cores = argc > 2 ? parse_positive(argv[2], "CORES") : ::sysconf(_SC_NPROCESSORS_ONLN);
  constexpr std::size_t kBytes = 150;  // about an ErrorState sample with its RTPS headers
  char buf[kBytes] = {};
  sockaddr_in ping_addr{}, pong_addr{};
  const int ping = bound_socket(ping_addr);
  const int pong = bound_socket(pong_addr);
  const pid_t child = ::fork();
  if (child < 0) die("fork");
  if (child == 0) {  // pong: answers every datagram
    ::close(ping);
    for (long i = 0; i < trips; ++i) {
      receive(pong, buf, sizeof buf);
      send_to(pong, ping_addr, buf, sizeof buf);
    }
    ::_exit(0);
  }
  ::close(pong);
  rusage self0{};
  ::getrusage(RUSAGE_SELF, &self0);
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < trips; ++i) {
    send_to(ping, pong_addr, buf, sizeof buf);
    receive(ping, buf, sizeof buf);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage self1{}, pong_usage{};
  ::getrusage(RUSAGE_SELF, &self1);
  int status = 0;
  if (::wait4(child, &status, 0, &pong_usage) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bench_loopback_floor: the pong process failed\n");
    return 1;
  }
  const double datagrams = 2.0 * static_cast<double>(trips);
  const double cpu_us = 1e6 * (cpu_s(self1) - cpu_s(self0) + cpu_s(pong_usage)) / datagrams;
  std::printf("loopback UDP ping-pong, %ld round trips of %zu bytes: %.1f us wall and %.1f us CPU per datagram\n",
              trips, kBytes, 1e6 * wall / datagrams, cpu_us);
  std::printf("lockstep ceiling at that cost on %ld cores (N^2 + N + 2 cross-process deliveries per 5 ms tick):\n",
              cores);
  for (int n : {2, 8, 16}) {
    const double tick_us = (n * n + n + 2) * cpu_us / static_cast<double>(cores);
    std::printf("  N = %2d: %4d deliveries, >= %.0f us per tick, <= %.1f sim s per wall s\n", n, n * n + n + 2, tick_us,
                5000.0 / tick_us);
  }
  return 0;
}
