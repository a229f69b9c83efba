#include "swarmsim/sweep/pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

#include "swarmsim/sweep/grid.hpp"

namespace swarmsim::sweep {

namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = -1;
  int fd = -1;
  std::size_t index = 0;
  std::string out;
  Clock::time_point start, deadline;
};

RunResult failed(std::string why) {
  RunResult r;
  r.ok = false;
  r.error = std::move(why);
  return r;
}

RunResult guarded(const std::function<RunResult()>& run) {
  try {
    return run();
  } catch (const std::exception& e) {
    return failed(std::string("exception: ") + e.what());
  } catch (...) {
    return failed("exception: unknown (not a std::exception)");
  }
}

std::string signal_text(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* desc = strsignal(sig);
  return "signal " + (abbrev ? "SIG" + std::string(abbrev) : std::to_string(sig)) +
         (desc ? " (" + std::string(desc) + ")" : "");
}

void write_all(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone: nothing to tell
    off += std::size_t(n);
  }
}

// In the child: never returns.
[[noreturn]] void child_main(const std::function<RunResult()>& run, int wfd, pid_t parent) {
  ::signal(SIGINT, SIG_IGN);  // Ctrl-C reaches the whole process group: the parent decides
  // A fatal signal kills the child plainly (the parent's handlers, e.g. a test framework's, must
  // not run in it); the parent reads the signal from the exit status.
  for (int sig : {SIGTERM, SIGPIPE, SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, SIG_DFL);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl took effect
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);     // a crashing run must not fill the disk with cores
  const RunResult r = guarded(run);
  write_all(wfd, encode(r) + "\n");
  ::_exit(0);  // no atexit handlers, no flushing of the parent's stdio buffers
}

pid_t wait_child(pid_t pid, int* status) {
  pid_t w;
  do w = ::waitpid(pid, status, 0);
  while (w < 0 && errno == EINTR);
  return w;
}

// The result of a child whose pipe reached EOF.
RunResult reap(Child& c) {
  ::close(c.fd);
  c.fd = -1;
  int status = 0;
  if (wait_child(c.pid, &status) < 0) return failed(std::string("waitpid: ") + std::strerror(errno));
  if (WIFSIGNALED(status)) return failed(signal_text(WTERMSIG(status)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return failed("child exited with status " + std::to_string(WEXITSTATUS(status)) + " and no result");
  const auto nl = c.out.find('\n');
  if (nl == std::string::npos) return failed("child exited without a result");
  try {
    return decode(std::string_view(c.out).substr(0, nl));
  } catch (const std::exception& e) {
    return failed(e.what());
  }
}

void kill_and_reap(Child& c) {
  ::kill(c.pid, SIGKILL);
  int status = 0;
  wait_child(c.pid, &status);
  if (c.fd >= 0) ::close(c.fd);
  c.fd = -1;
}

}  // namespace

RunResult run_here(const Scenario& s, const RunOne& run) {
  const auto t0 = Clock::now();
  RunResult r = guarded([&] { return run(s); });
  r.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

bool run_forked(const std::vector<Scenario>& runs, const RunOne& run, const PoolOptions& opt, const OnDone& on_done) {
  return run_forked(runs.size(), [&runs](std::size_t i) { return runs[i]; }, run, opt, on_done);
}

bool run_forked(std::size_t n, const ScenarioAt& scenario, const RunOne& run, const PoolOptions& opt,
                const OnDone& on_done) {
  return run_forked_indexed(n, scenario, [&run](std::size_t, const Scenario& s) { return run(s); }, opt, on_done);
}

bool run_forked_indexed(std::size_t n, const ScenarioAt& scenario, const RunAt& run, const PoolOptions& opt,
                        const OnDone& on_done) {
  if (opt.jobs < 1) throw SweepError("--jobs", "must be >= 1, got " + std::to_string(opt.jobs));
  std::vector<Child> running;
  std::size_t next = 0;
  const pid_t self = ::getpid();
  const auto stopped = [&] { return opt.stop && opt.stop->load(); };
  const auto kill_all = [&] {
    for (Child& c : running) kill_and_reap(c);
    running.clear();
  };
  const auto launch = [&](std::size_t i) {
    const Scenario s = scenario(i);
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
      const int err = errno;
      ::close(fds[0]);
      ::close(fds[1]);
      throw std::runtime_error(std::string("fork: ") + std::strerror(err));
    }
    if (pid == 0) {
      ::close(fds[0]);
      for (const Child& c : running) ::close(c.fd);  // siblings' pipes are not ours
      child_main([&] { return run(i, s); }, fds[1], self);
    }
    ::close(fds[1]);
    Child c;
    c.pid = pid;
    c.fd = fds[0];
    c.index = i;
    c.start = Clock::now();
    c.deadline = opt.timeout_s > 0 ? c.start + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(opt.timeout_s))
                                   : Clock::time_point::max();
    running.push_back(std::move(c));
  };
  const auto finish = [&](std::size_t k, RunResult r) {
    Child c = std::move(running[k]);
    running.erase(running.begin() + std::ptrdiff_t(k));
    r.wall_time_s = std::chrono::duration<double>(Clock::now() - c.start).count();
    on_done(c.index, r);
  };

  try {
    while (next < n || !running.empty()) {
      if (stopped()) {
        kill_all();
        return false;
      }
      while (running.size() < std::size_t(opt.jobs) && next < n) launch(next++);
      // Wait for output, the nearest deadline, or 100 ms (to see a stop request).
      auto wait = std::chrono::milliseconds(100);
      const auto now = Clock::now();
      for (const Child& c : running)
        if (c.deadline - now < wait) wait = std::chrono::duration_cast<std::chrono::milliseconds>(c.deadline - now);
      std::vector<pollfd> pfds;
      for (const Child& c : running) pfds.push_back({c.fd, POLLIN, 0});
      const int n = ::poll(pfds.data(), pfds.size(), int(std::max<std::int64_t>(0, wait.count())));
      if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
      // Read what arrived; reap the children whose pipe closed (back to front: erase keeps indices).
      for (std::size_t k = running.size(); k-- > 0;) {
        if (n <= 0 || !(pfds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        char buf[4096];
        const ssize_t got = ::read(running[k].fd, buf, sizeof buf);
        if (got > 0) {
          running[k].out.append(buf, std::size_t(got));
        } else if (got == 0 || errno != EINTR) {
          finish(k, reap(running[k]));
        }
      }
      const auto late = Clock::now();
      for (std::size_t k = running.size(); k-- > 0;)
        if (late >= running[k].deadline) {
          kill_and_reap(running[k]);
          finish(k, failed("timeout after " + number_text(opt.timeout_s) + " s (killed)"));
        }
    }
  } catch (...) {
    kill_all();
    throw;
  }
  return true;
}

}  // namespace swarmsim::sweep
