# The dds backend: plant/agent/orchestrator loops over the bus, and the process launcher.
add_library(swarmsim_dds src/plant_node.cpp src/agent_node.cpp src/collector.cpp)
target_include_directories(swarmsim_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_dds PUBLIC swarmsim_sim swarmsim_bus)
