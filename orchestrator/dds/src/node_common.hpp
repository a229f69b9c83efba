#pragma once
// Pieces every node uses: bounded waits that watch the stop flag, and Status publishing.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmsim/bus/bus.hpp"
#include "swarmsim/bus/discovery.hpp"
#include "swarmsim/bus/wall_clock.hpp"
#include "swarmsim/dds/nodes.hpp"

namespace swarmsim::dds {

using Clock = std::chrono::steady_clock;
inline constexpr auto kPollSlice = std::chrono::milliseconds(50);
inline constexpr auto kPeerCheckPeriod = std::chrono::milliseconds(10);  // the orchestrator reaps dead children this often

// Waits until every (endpoint, count) pair is matched, the timeout passes or stop is set.
struct MatchGoal {
  const bus::Endpoint* endpoint;
  int count;
  const char* what;
};
inline bool wait_all_matched(const std::vector<MatchGoal>& goals, std::chrono::nanoseconds timeout,
                             const std::atomic<bool>& stop, std::string& why) {
  const auto deadline = Clock::now() + timeout;
  for (const MatchGoal& g : goals) {
    while (g.endpoint->matched() < g.count) {
      if (stop.load()) {
        why = "stopped";
        return false;
      }
      if (Clock::now() >= deadline) {
        why = std::string(g.what) + " matched " + std::to_string(g.endpoint->matched()) + " of " +
              std::to_string(g.count);
        return false;
      }
      bus::wait_matched({g.endpoint}, g.count, kPollSlice);
    }
  }
  return true;
}

// Publishes this process's Status (transient-local, so a late orchestrator still sees it).
class StatusPublisher {
 public:
  StatusPublisher(bus::Participant& p, bus::ProcessKind kind, std::int32_t id, const std::string& run_id)
      : writer_(p.writer<bus::StatusMsg>()) {
    msg_.kind = kind;
    msg_.id = id;
    msg_.run_id = run_id;
    msg_.pid = static_cast<std::int32_t>(::getpid());
    msg_.vendor = p.vendor();
    msg_.participant_guid = p.guid();
  }
  void publish(bus::ProcessState state, const std::string& message = "") {
    msg_.state = state;
    msg_.message = message.substr(0, bus::kMaxStringLength);
    msg_.stamp_wall_ns = bus::wall_clock_ns();
    writer_->write(msg_);
  }
  bus::StatusMsg& msg() { return msg_; }
  // Lets the last Status reach the orchestrator before the process exits (bounded).
  void flush() { writer_->wait_acknowledged(std::chrono::seconds(2)); }

 private:
  std::unique_ptr<bus::Writer<bus::StatusMsg>> writer_;
  bus::StatusMsg msg_;
};

// The plant's agent_lost event (the collector reads id and tick back from it, parse_event).
inline std::string agent_lost_message(const Scenario& s, DroneId id, std::int64_t k, double t, const char* detected_by,
                                      double silent_s, int writers_not_alive) {
  char msg[240];
  std::snprintf(msg, sizeof msg,
                "agent_lost id=%d tick=%lld t=%.3f policy=hold_then_motors_off hold_s=%g detected_by=%s "
                "silent_s=%.3f lease_s=%g writers_not_alive=%d",
                id, static_cast<long long>(k), t, s.faults.command_hold_s, detected_by, silent_s, s.faults.lease_s,
                writers_not_alive);
  return msg;
}

// A Status message as an event: "agent_lost id=2 t=1.5 policy=x" -> {"event": "agent_lost", "id": 2,
// "t": 1.5, "policy": "x", "message": the text}; finite numbers become numbers.
inline nlohmann::json parse_event(const std::string& text) {
  nlohmann::json j = nlohmann::json::object();
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find(' ', pos), text.size());
    const std::string word = text.substr(pos, end - pos);
    const std::size_t eq = word.find('=');
    if (eq == std::string::npos) {
      if (pos == 0) j["event"] = word;
    } else {
      const std::string v = word.substr(eq + 1);
      char* stop = nullptr;
      const double d = std::strtod(v.c_str(), &stop);
      if (!v.empty() && stop && *stop == '\0' && std::isfinite(d))  // "nan" stays text: JSON has no NaN
        j[word.substr(0, eq)] = d;
      else
        j[word.substr(0, eq)] = v;
    }
    pos = end + 1;
  }
  j["message"] = text;
  return j;
}

// The orchestrator's RunControl `command` for this run (transient-local: a late reader gets it).
std::optional<bus::RunControlMsg> wait_run_command(bus::Reader<bus::RunControlMsg>& r, const NodeOptions& o,
                                                   bus::RunCommand command, std::chrono::nanoseconds timeout,
                                                   const std::atomic<bool>& stop);

}  // namespace swarmsim::dds
