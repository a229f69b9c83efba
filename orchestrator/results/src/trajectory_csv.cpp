#include "swarmsim/sim/trajectory_csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "swarmsim/scenario/setup.hpp"
#include "append_number.hpp"
#include "trajectory_hdf5.hpp"

namespace swarmsim::sim {

namespace {
void put(std::string& out, double v) {
  append_number(out, v);
  out.push_back(',');
}
void put(std::string& out, const Vec3& v) {
  put(out, v.x());
  put(out, v.y());
  put(out, v.z());
}
}  // namespace

TrajectoryFormat parse_trajectory_format(std::string_view name) {
  if (name == "csv") return TrajectoryFormat::csv;
  if (name == "hdf5") return TrajectoryFormat::hdf5;
  throw std::invalid_argument("trajectory format must be csv or hdf5, got '" + std::string(name) + "'");
}

const char* trajectory_file_name(TrajectoryFormat f) {
  return f == TrajectoryFormat::hdf5 ? "trajectories.h5" : "trajectories.csv";
}

std::uint64_t trajectory_bytes_estimate(const Scenario& s, const TrajectoryOptions& o) {
  const auto every = static_cast<std::uint64_t>(std::max<std::int64_t>(o.every, 1));
  const std::uint64_t ticks = (static_cast<std::uint64_t>(tick_count(s)) + every - 1) / every;  // k = 0, every, ...
  return ticks * s.drones.size() * (o.format == TrajectoryFormat::hdf5 ? kHdf5RowBytes : kTypicalRowBytes);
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

namespace {
std::int64_t checked_every(std::int64_t every) {
  if (every < 1) throw std::invalid_argument("trajectories: every must be >= 1, got " + std::to_string(every));
  return every;
}
}  // namespace

TrajectorySink::TrajectorySink(std::int64_t every) : every_(checked_every(every)), buf_(trajectory_csv_header()) {}

TrajectorySink::TrajectorySink(const std::filesystem::path& file, const TrajectoryOptions& o)
    : file_(file), every_(checked_every(o.every)) {
  if (o.format == TrajectoryFormat::hdf5) {
    h5_ = std::make_unique<Hdf5TrajectoryWriter>(file, o.every);
    return;
  }
  buf_ = trajectory_csv_header();
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot create", file, errno);
  buf_.reserve(kFlushBytes + (std::size_t{1} << 16));
}

TrajectorySink::~TrajectorySink() {
  if (fd_ >= 0) ::close(fd_);
}

void TrajectorySink::add(const TickFrame& f) {
  if (f.k % every_ != 0) return;
  if (h5_) {
    h5_->add(f);
    return;
  }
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
  if (h5_) {
    h5_->finish();
    return;
  }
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
