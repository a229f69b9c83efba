# Sweeps and margins over the inproc backend (or any RunOne): grid, key application, forked
# worker pool, CSV, statistics, bisection. Used by `swarm sweep` and `swarm margin`.
find_package(fmt REQUIRED)
add_library(swarmsim_sweep
  src/grid.cpp
  src/keys.cpp
  src/run_result.cpp
  src/pool.cpp
  src/stats.cpp
  src/sweep.cpp
  src/margin.cpp
  src/set_args.cpp
  src/margin_report.cpp
)
target_include_directories(swarmsim_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_sweep PUBLIC swarmsim_results swarmsim_scenario swarmsim_netem nlohmann_json::nlohmann_json fmt::fmt PRIVATE swarmsim_inproc)
