#pragma once
// The processes' typed Status fields as the JSON of metrics.json (docs/RESULTS.md): events and reports.
#include <nlohmann/json.hpp>

#include "swarmsim/bus/messages.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::dds {

// A peer's string as valid UTF-8 (each invalid byte U+FFFD): what metrics.json and its summary can hold.
std::string peer_text(const std::string& bytes);

// "plant 0", "agent 3": how results name a process.
std::string process_name(bus::ProcessKind k, std::int32_t id);

// An event of a Status (its kind none and state failed: the failure), with the process, the message and,
// for agent_lost, the plant's policy; e.g. {"event": "agent_lost", "id": 2, "tick": 300, "t": 1.5,
// "detected_by": "deadline", "silent_s": 0.51, "policy": "hold_then_motors_off", "hold_s": 0.1, ...}.
nlohmann::json event_json(const Scenario& s, const bus::StatusMsg& m);

// {"non_finite": 0, "unknown_id": 3, ...}: samples dropped at a node's edge, by reason.
nlohmann::json rejected_json(const std::array<std::uint64_t, 5>& counts);

// A real-time node's end-of-run figures (plant: command misses, late wake-ups; agent: ticks, skipped,
// late, age of the samples used), with its rejected_* counts.
nlohmann::json realtime_report_json(const bus::StatusMsg& m);

}  // namespace swarmsim::dds
