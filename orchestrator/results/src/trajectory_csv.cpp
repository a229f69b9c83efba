#include "swarmsim/sim/trajectory_csv.hpp"

#include <algorithm>
#include <stdexcept>

#include "swarmsim/scenario/setup.hpp"
#include "append_number.hpp"
#include "streamed_file.hpp"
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
  const std::uint64_t rows = ticks * s.drones.size();
  if (o.format == TrajectoryFormat::csv) return rows * kTypicalRowBytes;
  const std::uint64_t chunks = std::max<std::uint64_t>(1, (rows + kHdf5ChunkRows - 1) / kHdf5ChunkRows);
  constexpr std::uint64_t index_bytes = 64;  // per chunk, in the chunk index
  return chunks * (kHdf5ChunkRows * kHdf5RowBytes + index_bytes) + kHdf5OverheadBytes;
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
std::int64_t checked_every(std::int64_t every) {
  if (every < 1) throw std::invalid_argument("trajectories: every must be >= 1, got " + std::to_string(every));
  return every;
}
}  // namespace

TrajectorySink::TrajectorySink(std::int64_t every) : every_(checked_every(every)), buf_(trajectory_csv_header()) {}

TrajectorySink::TrajectorySink(const std::filesystem::path& file, const TrajectoryOptions& o) : every_(checked_every(o.every)) {
  if (o.format == TrajectoryFormat::hdf5) {
    h5_ = std::make_unique<Hdf5TrajectoryWriter>(file, o.every);
    return;
  }
  buf_ = trajectory_csv_header();
  file_ = std::make_unique<StreamedFile>(file);
  buf_.reserve(kStreamPieceBytes + (std::size_t{1} << 16));
}

TrajectorySink::~TrajectorySink() = default;

void TrajectorySink::add(const TickFrame& f) {
  if (f.k % every_ != 0) return;
  if (h5_) {
    h5_->add(f);
    return;
  }
  append_trajectory_rows(f, buf_);
  if (file_ && buf_.size() >= kStreamPieceBytes) flush();
}

void TrajectorySink::flush() {
  file_->write(buf_);
  buf_.clear();
}

void TrajectorySink::finish() {
  if (h5_) {
    h5_->finish();
    return;
  }
  if (!file_) return;
  flush();
  file_->finish();
}

}  // namespace swarmsim::sim
