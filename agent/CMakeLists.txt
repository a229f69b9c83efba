# Controller library (pure: the thesis law, SO(3) maths). Eigen only: no DDS, no I/O, no clock.
add_library(swarmsim_agent
  src/thrust_direction.cpp
  src/reference.cpp
  src/position_law.cpp
  src/attitude_law.cpp
  src/controller.cpp
)
target_include_directories(swarmsim_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_agent PUBLIC swarmsim_core)

# swarm-agent: the thin process shell around the agent node (dds backend).
add_executable(swarm_agent swarm_agent_main.cpp)
set_target_properties(swarm_agent PROPERTIES OUTPUT_NAME swarm-agent)
target_link_libraries(swarm_agent PRIVATE swarmsim_dds_cli)
