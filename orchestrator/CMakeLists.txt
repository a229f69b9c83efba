# Scenario files (YAML, strict) -> swarmsim::Scenario.
add_library(swarmsim_scenario
  src/yaml_reader.cpp
  src/links_yaml.cpp
)
target_include_directories(swarmsim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_scenario PUBLIC swarmsim_core swarmsim_netem yaml-cpp)
