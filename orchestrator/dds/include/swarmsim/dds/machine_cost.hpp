#pragma once
// This machine's side of the real-time load estimate (realtime_load.hpp), measured when asked.
namespace swarmsim::dds {

// CPU per loopback UDP datagram with its wake-up [us]: this thread and a forked child ping-pong a
// 150-byte datagram (about an ErrorState sample with its RTPS headers) `round_trips` times, each
// blocked in recv() as a DDS receive thread is; their CPU (this thread's rusage and the child's from
// wait4) over the datagrams: what bench/dds/loopback_floor.cpp measures. Between two processes, as
// DDS deliveries are (two threads measured 8 us where processes took 10-15). Call it before any
// other thread starts (fork). Throws std::runtime_error on a socket error or a lost datagram.
double measure_datagram_cpu_us(int round_trips = 2000);

// The cores this process may run on: its CPU affinity, or fewer under a cgroup (v2) cpu.max quota.
double usable_cores();

}  // namespace swarmsim::dds
