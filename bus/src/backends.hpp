#pragma once
// Backend factories; the config has been validated by make_participant.
#include <memory>

#include "swarmsim/bus/bus.hpp"

namespace swarmsim::bus::detail {

std::unique_ptr<Participant> make_memory_participant(const BusConfig& config);
#ifdef SWARMSIM_BUS_HAVE_FASTDDS
std::unique_ptr<Participant> make_fast_participant(const BusConfig& config);
#endif
#ifdef SWARMSIM_BUS_HAVE_CYCLONEDDS
std::unique_ptr<Participant> make_cyclone_participant(const BusConfig& config);
#endif

}  // namespace swarmsim::bus::detail
