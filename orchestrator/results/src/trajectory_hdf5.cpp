#include "trajectory_hdf5.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

#include "swarmsim/sim/trajectory_csv.hpp"

namespace swarmsim::sim {

namespace {

// The innermost message of HDF5's error stack; for a failed system call, the OS's reason
// (HDF5's sec2 driver writes "... error message = 'File too large', ...").
herr_t innermost(unsigned n, const H5E_error2_t* e, void* out) {
  if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
  return 0;
}

// HDF5's reason for the error just reported (every API call clears the stack when it starts: read it
// before the next one).
std::string reason() {
  std::string desc;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &desc);
  H5Eclear2(H5E_DEFAULT);
  const std::string key = "error message = '";
  if (const auto at = desc.find(key); at != std::string::npos) {
    const auto end = desc.find('\'', at + key.size());
    desc = desc.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
  }
  return desc.empty() ? "HDF5 error" : desc;
}

[[noreturn]] void fail(const char* what, const std::filesystem::path& p, const std::string& why) {
  throw std::runtime_error(std::string(what) + " '" + p.string() + "': " + why);
}

// The compound type of Row in memory, one field per CSV column, named as in the CSV header.
hid_t row_type() {
  using Row = Hdf5TrajectoryWriter::Row;
  std::vector<std::string> names;
  std::stringstream header(trajectory_csv_header());
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  names.back().erase(names.back().find_last_not_of('\n') + 1);
  if (names.size() != 2 + 23 + 1) throw std::logic_error("trajectories.h5: the row does not match the CSV header");
  const hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(Row));
  H5Tinsert(t, names[0].c_str(), HOFFSET(Row, t), H5T_NATIVE_DOUBLE);
  H5Tinsert(t, names[1].c_str(), HOFFSET(Row, id), H5T_NATIVE_INT32);
  for (std::size_t i = 0; i < 23; ++i)
    H5Tinsert(t, names[2 + i].c_str(), HOFFSET(Row, c) + i * sizeof(double), H5T_NATIVE_DOUBLE);
  const hid_t str = H5Tcopy(H5T_C_S1);
  H5Tset_size(str, sizeof(Row::status));
  H5Tset_strpad(str, H5T_STR_NULLPAD);
  H5Tinsert(t, names[25].c_str(), HOFFSET(Row, status), str);
  H5Tclose(str);
  return t;
}

void put(double*& c, const Vec3& v) {
  *c++ = v.x();
  *c++ = v.y();
  *c++ = v.z();
}

}  // namespace

Hdf5TrajectoryWriter::Hdf5TrajectoryWriter(const std::filesystem::path& file, std::int64_t every) : file_(file) {
  try {
    open(every);
  } catch (...) {
    close_all();  // the destructor does not run for a constructor that threw
    throw;
  }
}

void Hdf5TrajectoryWriter::open(std::int64_t every) {
  const std::filesystem::path& file = file_;
  // No clean-up at exit: after a failed write (a full disk) HDF5 1.10 cannot close the file, and its
  // exit handler would crash on it. Every file is closed by finish(); the process's end frees the rest.
  H5dont_atexit();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not stderr
  rows_.reserve(kChunkRows);
  mem_type_ = row_type();
  const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_obj_track_times(fcpl, false);  // no timestamps: equal runs give byte-identical files
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);  // closing the file closes the dataset too (after a failed write)
  file_id_ = H5Fcreate(file.c_str(), H5F_ACC_EXCL, fcpl, fapl);
  const std::string why = file_id_ < 0 ? reason() : "";
  H5Pclose(fapl);
  H5Pclose(fcpl);
  if (file_id_ < 0) fail("cannot create", file, why);
  const hid_t file_type = H5Tcopy(mem_type_);
  H5Tpack(file_type);  // no padding on disk
  if (H5Tget_size(file_type) != kHdf5RowBytes) throw std::logic_error("trajectories.h5: row size is not kHdf5RowBytes");
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = kChunkRows;
  const hid_t space = H5Screate_simple(1, &zero, &unlimited);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &chunk);
  H5Pset_obj_track_times(dcpl, false);
  dset_ = H5Dcreate2(file_id_, "trajectories", file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  const std::string why_d = dset_ < 0 ? reason() : "";
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Tclose(file_type);
  if (dset_ < 0) fail("cannot create", file, why_d);
  const long long every_ll = every;
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(dset_, "every", H5T_STD_I64LE, scalar, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t ok = attr < 0 ? -1 : H5Awrite(attr, H5T_NATIVE_LLONG, &every_ll);
  const std::string why_a = ok < 0 ? reason() : "";
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(scalar);
  if (ok < 0) fail("cannot write", file, why_a);
}

Hdf5TrajectoryWriter::~Hdf5TrajectoryWriter() { close_all(); }

void Hdf5TrajectoryWriter::close_all() noexcept {
  if (dset_ >= 0) H5Dclose(dset_);
  if (mem_type_ >= 0) H5Tclose(mem_type_);
  if (file_id_ >= 0) H5Fclose(file_id_);
  dset_ = mem_type_ = file_id_ = H5I_INVALID_HID;
  H5Eclear2(H5E_DEFAULT);
}

void Hdf5TrajectoryWriter::add(const TickFrame& f) {
  for (const DroneTick& d : f.drones) {
    Row& r = rows_.emplace_back();
    r.t = f.t;
    r.id = d.id;
    double* c = r.c;
    put(c, d.x.rho_W);
    put(c, d.x.v_W);
    *c++ = d.x.q_WB.w();
    *c++ = d.x.q_WB.x();
    *c++ = d.x.q_WB.y();
    *c++ = d.x.q_WB.z();
    put(c, d.x.w_B);
    *c++ = d.u.f_N;
    put(c, d.u.tau_B);
    put(c, d.e.p_e_F);
    put(c, d.e.v_e_F);
    std::memset(r.status, 0, sizeof r.status);
    const char* st = d.is_virtual ? "virtual" : agent::to_string(d.status);
    std::strncpy(r.status, st, sizeof r.status);
    if (rows_.size() >= kChunkRows) flush();
  }
}

void Hdf5TrajectoryWriter::flush() {
  if (rows_.empty()) return;
  const hsize_t n = rows_.size(), total = written_ + n;
  if (H5Dset_extent(dset_, &total) < 0) fail("cannot write", file_, reason());
  const hid_t space = H5Dget_space(dset_);
  const hid_t mem = H5Screate_simple(1, &n, nullptr);
  herr_t ok = H5Sselect_hyperslab(space, H5S_SELECT_SET, &written_, nullptr, &n, nullptr);
  if (ok >= 0) ok = H5Dwrite(dset_, mem_type_, mem, space, H5P_DEFAULT, rows_.data());
  const std::string why = ok < 0 ? reason() : "";
  H5Sclose(mem);
  H5Sclose(space);
  if (ok < 0) fail("cannot write", file_, why);
  written_ = total;
  rows_.clear();
}

void Hdf5TrajectoryWriter::finish() {
  if (file_id_ < 0) return;
  flush();
  herr_t ok = H5Dclose(dset_);
  dset_ = H5I_INVALID_HID;
  if (ok >= 0) ok = H5Fflush(file_id_, H5F_SCOPE_LOCAL);  // writes the metadata: the file is whole from here on
  if (ok >= 0) ok = H5Fclose(file_id_);
  if (ok < 0) fail("cannot close", file_, reason());
  file_id_ = H5I_INVALID_HID;
  close_all();
  const int fd = ::open(file_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot flush '" + file_.string() + "': " + std::strerror(err));
  }
  ::close(fd);
}

}  // namespace swarmsim::sim
