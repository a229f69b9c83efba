# Header-only maths and vocabulary types shared by the pure libraries (Eigen only).
add_library(swarmsim_core INTERFACE)
target_include_directories(swarmsim_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_core INTERFACE Eigen3::Eigen)
