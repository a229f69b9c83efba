# Dynamics library (pure: rigid body (3.76), ground, RK4). Eigen only.
add_library(swarmsim_plant src/dynamics.cpp)
target_include_directories(swarmsim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_plant PUBLIC swarmsim_core)

# swarm-plant: the thin process shell around the plant node (dds backend).
add_executable(swarm_plant swarm_plant_main.cpp)
set_target_properties(swarm_plant PROPERTIES OUTPUT_NAME swarm-plant)
target_link_libraries(swarm_plant PRIVATE swarmsim_dds_cli)
