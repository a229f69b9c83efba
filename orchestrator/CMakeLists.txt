# Scenario files (YAML, strict) -> swarmsim::Scenario.
add_library(swarmsim_scenario
  src/yaml_reader.cpp
  src/links_yaml.cpp
  src/scenario_yaml.cpp
  src/scenario_validate.cpp
)
target_include_directories(swarmsim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_scenario PUBLIC swarmsim_core swarmsim_netem yaml-cpp)

# The `swarm` command line (one file per subcommand, see cli/commands.hpp).
add_executable(swarm
  cli/swarm_main.cpp
  cli/check_command.cpp
)
target_link_libraries(swarm PRIVATE swarmsim_scenario CLI11::CLI11)

# The simulation engine (inproc backend, metrics, results) and `swarm run`.
add_subdirectory(sim)
target_sources(swarm PRIVATE cli/run_command.cpp cli/stop_signal.cpp)
target_link_libraries(swarm PRIVATE swarmsim_sim)

# The dds backend (processes over the bus).
add_subdirectory(dds)
target_link_libraries(swarm PRIVATE swarmsim_dds_launch)

# Sweeps and margins (grid, forked worker pool, bisection) and `swarm sweep`, `swarm margin`.
add_subdirectory(sweep)
target_sources(swarm PRIVATE cli/sweep_command.cpp cli/margin_command.cpp)
target_link_libraries(swarm PRIVATE swarmsim_sweep)
