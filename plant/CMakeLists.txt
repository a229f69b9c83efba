# Dynamics library (pure: rigid body (3.76), ground, RK4). Eigen only.
add_library(swarmsim_plant src/dynamics.cpp)
target_include_directories(swarmsim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_plant PUBLIC swarmsim_core)
