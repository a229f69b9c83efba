# The simulation engine shared by the backends: setup, inproc loop, metrics, results. No DDS.
add_library(swarmsim_sim
  src/setup.cpp
  src/inbox.cpp
  src/inproc.cpp
  src/metrics.cpp
  src/trajectory_csv.cpp
  src/results_dir.cpp
  src/results.cpp
)
target_include_directories(swarmsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_sim PUBLIC swarmsim_agent swarmsim_plant swarmsim_netem swarmsim_scenario
                                          nlohmann_json::nlohmann_json)
