# Link models (pure, seeded; Eigen only): channel decisions, presets, config validation.
add_library(swarmsim_netem
  src/rng.cpp
  src/delay.cpp
  src/quantise.cpp
  src/channel.cpp
  src/log_histogram.cpp
  src/link_config.cpp
  src/presets.cpp
  src/link.cpp
)
target_include_directories(swarmsim_netem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_netem PUBLIC swarmsim_core)
