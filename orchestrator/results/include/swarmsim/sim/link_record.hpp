#pragma once
// link_record.csv: for every directed link and control tick, what the receiver read (fresh, held,
// predicted, zeroed or nothing), the age of that data and the samples the channel lost or
// delivered late, run-length coded: one row per stretch of ticks over which the reading goes on
// the same way (docs/RESULTS.md). Written by `swarm run --link-record`, inproc and dds lockstep alike.
#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/netem/link.hpp"

namespace swarmsim::agent {
class Inbox;
}

namespace swarmsim::sim {

// Column names, in order (units in docs/RESULTS.md).
const char* link_record_csv_header();

class LinkRecorder {
 public:
  // Tick k (time t) of every incoming link of `inbox` from a flying sender, after its read(t).
  // Call it for the receivers in the same order every tick.
  void add(std::int64_t k, double t, const agent::Inbox& inbox);
  // The CSV: the header, then every link's rows in tick order, links in the order first added.
  std::string csv() const;

 private:
  struct Run {               // the open row of one link
    std::int64_t from = 0, to = 0;
    std::int64_t k = 0, ticks = 0;
    double t = 0.0;
    netem::ReadSource source = netem::ReadSource::no_data;
    double age_s = 0.0;
    std::int64_t seq = netem::kNoSeq, last_seq = netem::kNoSeq;
    std::int64_t lost = 0, late = 0;        // within the row
    std::int64_t lost_total = 0, late_total = 0;  // the link's counts after the previous tick
    std::string rows;        // the closed rows
  };
  void close(Run& r) const;

  std::size_t next_ = 0;     // the next link of this tick, in add() order
  std::int64_t tick_ = -1;
  std::vector<Run> runs_;
};

}  // namespace swarmsim::sim
