#include "swarmsim/sim/trajectory_csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::sim {

namespace {
void put(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
  out.push_back(',');
}
void put(std::string& out, const Vec3& v) {
  put(out, v.x());
  put(out, v.y());
  put(out, v.z());
}
}  // namespace

std::uint64_t trajectory_bytes_estimate(const Scenario& s) {
  return static_cast<std::uint64_t>(tick_count(s)) * s.drones.size() * kTypicalRowBytes;
}

const char* trajectory_csv_header() {
  return "t,id,x,y,z,vx,vy,vz,qw,qx,qy,qz,wx,wy,wz,f,tau_x,tau_y,tau_z,"
         "p_e_x,p_e_y,p_e_z,v_e_x,v_e_y,v_e_z,status\n";
}

void append_trajectory_rows(const TickFrame& f, std::string& out) {
  for (const DroneTick& d : f.drones) {
    put(out, f.t);
    out += std::to_string(d.id);
    out.push_back(',');
    put(out, d.x.rho_W);
    put(out, d.x.v_W);
    put(out, d.x.q_WB.w());
    put(out, d.x.q_WB.x());
    put(out, d.x.q_WB.y());
    put(out, d.x.q_WB.z());
    put(out, d.x.w_B);
    put(out, d.u.f_N);
    put(out, d.u.tau_B);
    put(out, d.e.p_e_F);
    put(out, d.e.v_e_F);
    out += d.is_virtual ? "virtual" : agent::to_string(d.status);
    out.push_back('\n');
  }
}

namespace {
constexpr std::size_t kFlushBytes = std::size_t{4} << 20;  // streamed: write in 4 MiB pieces

[[noreturn]] void fail(const char* what, const std::filesystem::path& p, int err) {
  throw std::runtime_error(std::string(what) + " '" + p.string() + "': " + std::strerror(err));
}
}  // namespace

TrajectorySink::TrajectorySink() : buf_(trajectory_csv_header()) {}

TrajectorySink::TrajectorySink(const std::filesystem::path& file) : file_(file), buf_(trajectory_csv_header()) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot create", file, errno);
  buf_.reserve(kFlushBytes + (std::size_t{1} << 16));
}

TrajectorySink::~TrajectorySink() {
  if (fd_ >= 0) ::close(fd_);
}

void TrajectorySink::add(const TickFrame& f) {
  append_trajectory_rows(f, buf_);
  if (fd_ >= 0 && buf_.size() >= kFlushBytes) flush();
}

void TrajectorySink::flush() {
  std::size_t done = 0;
  while (done < buf_.size()) {
    const ssize_t w = ::write(fd_, buf_.data() + done, buf_.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) fail("cannot write", file_, errno);
    done += static_cast<std::size_t>(w);
  }
  buf_.clear();
}

void TrajectorySink::finish() {
  if (fd_ < 0) return;
  flush();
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
