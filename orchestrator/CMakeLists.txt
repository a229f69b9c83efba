# The orchestrator: results, the inproc backend, the dds backend's launcher and collector, sweeps and
# margins, and the `swarm` command line (one file per subcommand, see cli/commands.hpp).

# Frames, metrics, trajectories (CSV, HDF5), results directories and the summary. No DDS.
add_library(swarmsim_results
  results/src/frame.cpp
  results/src/metrics.cpp
  results/src/sanity.cpp
  results/src/trajectory_csv.cpp
  results/src/trajectory_hdf5.cpp
  results/src/results_dir.cpp
  results/src/results.cpp
)
target_include_directories(swarmsim_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/results/include)
target_link_libraries(swarmsim_results PUBLIC swarmsim_agent swarmsim_scenario nlohmann_json::nlohmann_json PRIVATE HDF5::HDF5)

# The inproc backend: the agent and plant steps composed in one process. No DDS.
add_library(swarmsim_inproc inproc/src/inproc.cpp)
target_include_directories(swarmsim_inproc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/inproc/include)
target_link_libraries(swarmsim_inproc PUBLIC swarmsim_results PRIVATE swarmsim_agent_step swarmsim_plant_step swarmsim_plant)

# The dds backend: the collector (lockstep, real time) and the launcher of swarm-plant and swarm-agent.
add_library(swarmsim_dds dds/src/collector.cpp dds/src/collector_realtime.cpp dds/src/status_json.cpp dds/src/launcher.cpp)
target_include_directories(swarmsim_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/dds/include)
target_link_libraries(swarmsim_dds PUBLIC swarmsim_node swarmsim_results PRIVATE swarmsim_agent_step swarmsim_plant_step)
target_compile_definitions(swarmsim_dds PRIVATE SWARMSIM_PLANT_EXE="$<TARGET_FILE:swarm_plant>"
                                                SWARMSIM_AGENT_EXE="$<TARGET_FILE:swarm_agent>")
add_dependencies(swarmsim_dds swarm_plant swarm_agent)

# Sweeps and margins over any RunOne: grid, key application, forked worker pool, CSV, statistics, bisection.
add_subdirectory(sweep)

add_executable(swarm
  cli/swarm_main.cpp
  cli/check_command.cpp
  cli/run_command.cpp
  cli/stop_signal.cpp
  cli/sweep_command.cpp
  cli/margin_command.cpp
)
target_link_libraries(swarm PRIVATE swarmsim_scenario swarmsim_inproc swarmsim_dds swarmsim_sweep CLI11::CLI11)
