# The dds backend: plant/agent/orchestrator loops over the bus, and the process launcher.
add_library(swarmsim_dds src/plant_node.cpp src/agent_node.cpp src/collector.cpp src/realtime.cpp src/edge.cpp)
target_include_directories(swarmsim_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_dds PUBLIC swarmsim_sim swarmsim_bus)
add_library(swarmsim_dds_cli src/node_cli.cpp)
target_include_directories(swarmsim_dds_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_dds_cli PUBLIC swarmsim_dds CLI11::CLI11)

add_library(swarmsim_dds_launch src/launcher.cpp)
target_include_directories(swarmsim_dds_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_dds_launch PUBLIC swarmsim_dds swarmsim_scenario)
target_compile_definitions(swarmsim_dds_launch PRIVATE SWARMSIM_PLANT_EXE="$<TARGET_FILE:swarm_plant>"
                                                       SWARMSIM_AGENT_EXE="$<TARGET_FILE:swarm_agent>")
add_dependencies(swarmsim_dds_launch swarm_plant swarm_agent)
