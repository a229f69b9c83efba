# Link models (pure, seeded; Eigen only).
add_library(swarmsim_netem INTERFACE)
target_include_directories(swarmsim_netem INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_netem INTERFACE swarmsim_core)
