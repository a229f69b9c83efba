# The dynamics (pure: rigid body (3.76), ground, RK4; point masses (3.1), (3.58)). Eigen only.
add_library(swarmsim_plant src/dynamics.cpp src/point_mass.cpp)
target_include_directories(swarmsim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_plant PUBLIC swarmsim_core)

# The plant's step (pure): every flying drone one tick, with the actuator policy.
add_library(swarmsim_plant_step src/plant_step.cpp src/plant_models.cpp)
target_include_directories(swarmsim_plant_step PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_plant_step PUBLIC swarmsim_scenario swarmsim_plant swarmsim_netem)

# The plant process's loops (lockstep, real time) on the bus.
add_library(swarmsim_plant_node src/plant_node.cpp src/plant_realtime.cpp)
target_include_directories(swarmsim_plant_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_plant_node PUBLIC swarmsim_node PRIVATE swarmsim_plant_step)

# swarm-plant: the thin process shell.
add_executable(swarm_plant swarm_plant_main.cpp)
set_target_properties(swarm_plant PROPERTIES OUTPUT_NAME swarm-plant)
target_link_libraries(swarm_plant PRIVATE swarmsim_plant_node swarmsim_node)
