#include "swarmsim/sim/trajectory_csv.hpp"

#include <charconv>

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

}  // namespace swarmsim::sim
