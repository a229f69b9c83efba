// security-peer: one participant of the hostile-participant test, in its own process (as in a real run:
// one identity per process). Every 5 ms it writes ErrorState and Command as drone --id with --marker in
// p_e[0] and f, takes what it receives, and prints one JSON line of counts every 50 ms until SIGTERM or
// --timeout: {"in": samples from others, "err": {marker: n}, "cmd": {marker: n}} or {"refused": why}.
// The lines go to --report FILE if given (Fast DDS logs to stdout from its own thread, and a log line
// written through several calls can land in the middle of one of ours), else to stdout.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "swarmsim/bus/bus.hpp"

using namespace swarmsim::bus;

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_term(int) { g_stop.store(true); }

nlohmann::json counts(const std::map<double, long>& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [marker, n] : m) j[std::to_string(static_cast<int>(marker))] = n;
  return j;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"security-peer: a writer/reader of the DDS-Security tests"};
  BusConfig c;
  std::string vendor, dir, identity;
  double marker = 0, timeout_s = 60;
  std::int32_t id = 0;
  bool write = true;
  app.add_option("--vendor", vendor)->required();
  app.add_option("--domain", c.domain_id)->required();
  app.add_option("--partition", c.partition)->required();
  app.add_option("--secure", dir, "Files of make-security.sh; absent: unsecured");
  app.add_option("--identity", identity);
  app.add_option("--marker", marker)->required();
  app.add_option("--id", id)->required();
  app.add_option("--timeout", timeout_s);
  std::string report_path;
  app.add_option("--report", report_path, "Write the JSON lines to this file instead of stdout");
  app.add_flag("!--read-only", write, "Only read (the honest plant)");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, on_term);
  std::FILE* report = report_path.empty() ? stdout : std::fopen(report_path.c_str(), "w");
  if (report == nullptr) {
    std::fprintf(stderr, "security-peer: cannot write %s\n", report_path.c_str());
    return 2;
  }
  auto line = [report](const nlohmann::json& j) {
    std::fprintf(report, "%s\n", j.dump().c_str());
    std::fflush(report);
  };
  c.vendor = parse_vendor(vendor);
  c.max_participants = 12;
  if (!dir.empty()) c.security = {dir, identity};

  std::unique_ptr<Participant> p;
  std::unique_ptr<Reader<ErrorStateMsg>> err_r;
  std::unique_ptr<Reader<CommandMsg>> cmd_r;
  std::unique_ptr<Writer<ErrorStateMsg>> err_w;
  std::unique_ptr<Writer<CommandMsg>> cmd_w;
  try {
    p = make_participant(c);
    err_r = p->reader<ErrorStateMsg>();
    cmd_r = p->reader<CommandMsg>();
    if (write) {
      err_w = p->writer<ErrorStateMsg>();
      cmd_w = p->writer<CommandMsg>();
    }
  } catch (const std::exception& e) {
    line({{"refused", e.what()}});
    return 0;
  }
  std::map<double, long> err, cmd;
  long in = 0;
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  for (std::int64_t seq = 0; !g_stop.load(); ++seq) {
    const auto now = std::chrono::steady_clock::now();
    if (now - start > std::chrono::duration<double>(timeout_s)) break;
    if (write) {
      err_w->write(ErrorStateMsg{.id = id, .seq = seq, .p_e = {marker, 0, 0}});
      cmd_w->write(CommandMsg{.id = id, .tick = seq, .f = marker});
    }
    std::vector<ErrorStateMsg> es;
    err_r->take(es);
    for (const auto& m : es) {
      ++err[m.p_e[0]];
      in += m.p_e[0] != marker;  // its own samples come back (a reader matches its own writer)
    }
    std::vector<CommandMsg> cs;
    cmd_r->take(cs);
    for (const auto& m : cs) {
      ++cmd[m.f];
      in += m.f != marker;
    }
    if (now - last_print >= std::chrono::milliseconds(50)) {
      line({{"in", in}, {"err", counts(err)}, {"cmd", counts(cmd)}});
      last_print = now;
    }
    err_r->wait(std::chrono::milliseconds(5));  // pacing: about 200 Hz
  }
  line({{"in", in}, {"err", counts(err)}, {"cmd", counts(cmd)}, {"final", true}});
  return 0;
}
