#pragma once
// trajectories.h5: the columns of trajectories.csv as one chunked, extendible HDF5 table (a 1-D
// dataset `trajectories` of a compound type, one field per column; docs/RESULTS.md), written one
// chunk at a time, so memory stays at one chunk whatever the duration.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "swarmsim/sim/frame.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

namespace swarmsim::sim {

class Hdf5TrajectoryWriter {
 public:
  // Creates `file` exclusively; throws std::runtime_error naming the file and the reason.
  Hdf5TrajectoryWriter(const std::filesystem::path& file, std::int64_t every);
  ~Hdf5TrajectoryWriter();  // closes whatever is open, without throwing
  Hdf5TrajectoryWriter(const Hdf5TrajectoryWriter&) = delete;
  Hdf5TrajectoryWriter& operator=(const Hdf5TrajectoryWriter&) = delete;

  void add(const TickFrame& f);  // throws like the constructor (a full disk)
  void finish();                 // the rest written, the file closed and fsynced

  struct Row {                 // one drone at one tick, the CSV's column order
    double t;                  // s
    std::int32_t id;
    double c[23];              // x .. v_e_z
    char status[24];           // NUL-padded
  };
  static constexpr hsize_t kChunkRows = kHdf5ChunkRows;  // about 0.9 MB per chunk

 private:
  void open(std::int64_t every);
  void flush();
  void close_all() noexcept;
  std::filesystem::path file_;
  hid_t file_id_ = H5I_INVALID_HID, dset_ = H5I_INVALID_HID, mem_type_ = H5I_INVALID_HID;
  std::vector<Row> rows_;
  hsize_t written_ = 0;
};

}  // namespace swarmsim::sim
