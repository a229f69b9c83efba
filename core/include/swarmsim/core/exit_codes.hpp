#pragma once
// The exit codes of every executable (swarm, swarm-plant, swarm-agent): one table (docs/ARCHITECTURE.md).
namespace swarmsim {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;            // I/O, bus error, protocol violation, the plant died
inline constexpr int kExitInvalidScenario = 2;   // a scenario file failed to load or validate
inline constexpr int kExitUsage = 3;             // a bad command line
inline constexpr int kExitCollision = 4;         // swarm, --fail-on-collision: a pair came closer than 2 r
inline constexpr int kExitPeerLost = 5;          // a peer stopped answering mid-run (swarm: an agent; results written)
inline constexpr int kExitDiscoveryTimeout = 6;  // the processes of a run did not all find each other in time
inline constexpr int kExitUnphysical = 7;        // swarm, --fail-on-unphysical: the sanity monitor flagged the run
inline constexpr int kExitInterrupted = 130;     // SIGINT/SIGTERM: nothing written

}  // namespace swarmsim
