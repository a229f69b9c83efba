// The pre-run size estimate of trajectories.h5 (results_size.hpp, docs/RESULTS.md): HDF5 writes whole
// chunks of 4096 rows, so a run of a few rows takes the first chunk (4096 x 220 bytes, 0.9 MB) and
// the estimate must count it, else a run passes the disk check and then fails for space.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/setup.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

using namespace swarmsim;
namespace fs = std::filesystem;

namespace {
// The size of trajectories.h5 written by an inproc run of the crossing for `duration` seconds.
std::uintmax_t h5_size(const Scenario& s, const fs::path& dir) {
  const fs::path file = dir / "trajectories.h5";
  fs::remove(file);
  sim::TrajectorySink sink(file, {sim::TrajectoryFormat::hdf5, 1});
  sim::run_inproc(s, {.trajectories = &sink, .stop = nullptr, .link_record = nullptr, .on_frame = {}});
  sink.finish();
  return fs::file_size(file);
}
}  // namespace

TEST_CASE("trajectories.h5: the estimate holds the whole chunks HDF5 writes, the first one too", "[sim]") {
  const fs::path dir = fs::temp_directory_path() / ("swarmsim-h5size-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  Scenario s = load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/crossing-k5-0.5.yaml");
  const sim::TrajectoryOptions h5{sim::TrajectoryFormat::hdf5, 1};
  for (const double duration : {0.01, 10.245}) {  // a few rows; 2 drones x 2049 ticks = 4098 rows, two chunks
    CAPTURE(duration);
    s.duration_s = duration;
    const std::uintmax_t actual = h5_size(s, dir);
    const std::uint64_t rows = static_cast<std::uint64_t>(tick_count(s)) * s.drones.size();
    const std::uint64_t chunks = (rows + 4095) / 4096;
    INFO(rows << " rows, " << actual << " bytes written, estimate " << sim::trajectory_bytes_estimate(s, h5));
    CHECK(actual >= chunks * 4096 * 220);  // every chunk whole on disk
    CHECK(sim::trajectory_bytes_estimate(s, h5) >= actual);
    CHECK(sim::trajectory_bytes_estimate(s, h5) <= actual + 65536 + chunks * 64);
  }
  fs::remove_all(dir);
}
