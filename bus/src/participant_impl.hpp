#pragma once
// CRTP glue: implements the typed factories of Participant by calling the backend's templates
// Derived::new_writer<T>(const EndpointQos&) and Derived::new_reader<T>(const EndpointQos&).
#include "topics.hpp"

namespace swarmsim::bus::detail {

template <class Derived>
class ParticipantImpl : public Participant {
 protected:
  using Participant::Participant;

#define SWARMSIM_BUS_FACTORIES(MSG)                                                            \
  std::unique_ptr<Writer<MSG>> make_writer(Tag<MSG>, const QosProfile& q) override {           \
    return static_cast<Derived*>(this)->template new_writer<MSG>(resolve_qos<MSG>(q, config())); \
  }                                                                                            \
  std::unique_ptr<Reader<MSG>> make_reader(Tag<MSG>, const QosProfile& q) override {           \
    return static_cast<Derived*>(this)->template new_reader<MSG>(resolve_qos<MSG>(q, config())); \
  }
  SWARMSIM_BUS_FACTORIES(ErrorStateMsg)
  SWARMSIM_BUS_FACTORIES(SwarmStateMsg)
  SWARMSIM_BUS_FACTORIES(CommandMsg)
  SWARMSIM_BUS_FACTORIES(TickRecordMsg)
  SWARMSIM_BUS_FACTORIES(ClockMsg)
  SWARMSIM_BUS_FACTORIES(RunControlMsg)
  SWARMSIM_BUS_FACTORIES(StatusMsg)
#undef SWARMSIM_BUS_FACTORIES
};

}  // namespace swarmsim::bus::detail
