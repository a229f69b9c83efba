swarmsim_add_test(test_dds_nodes SOURCES test_nodes_memory.cpp LIBS swarmsim_dds swarmsim_scenario LABELS dds)
# The nodes' edge checks, pure (no DDS): orchestrator/dds/src/edge.hpp is private to swarmsim_dds.
swarmsim_add_test(test_dds_edge SOURCES test_edge.cpp LIBS swarmsim_dds swarmsim_scenario LABELS unit)
target_include_directories(test_dds_edge PRIVATE ${PROJECT_SOURCE_DIR}/orchestrator/dds/src)

# Process-level tests: `swarm run --backend dds` with real swarm-plant / swarm-agent processes.
# Each run has its own DDS domain (dds_test_support.hpp lists them) and a fresh temp directory.
set(SWARMSIM_DDS_EXES SWARMSIM_SWARM_EXE="$<TARGET_FILE:swarm>" SWARMSIM_PLANT_EXE="$<TARGET_FILE:swarm_plant>"
                      SWARMSIM_AGENT_EXE="$<TARGET_FILE:swarm_agent>")
foreach(t equal concurrent teardown attach stall faults tcp)
  swarmsim_add_test(test_dds_${t} SOURCES test_dds_${t}.cpp LIBS nlohmann_json::nlohmann_json LABELS dds)
  target_compile_definitions(test_dds_${t} PRIVATE ${SWARMSIM_DDS_EXES})
  add_dependencies(test_dds_${t} swarm swarm_plant swarm_agent)
endforeach()
set_tests_properties(test_dds_equal PROPERTIES TIMEOUT 400)
set_tests_properties(test_dds_concurrent test_dds_teardown test_dds_attach test_dds_stall test_dds_faults test_dds_tcp PROPERTIES TIMEOUT 240)
set_tests_properties(test_dds_faults PROPERTIES LABELS "dds;faults")
add_executable(rogue_writer rogue_writer.cpp)  # a hostile participant (test_dds_faults)
target_link_libraries(rogue_writer PRIVATE swarmsim_bus)
add_dependencies(test_dds_faults rogue_writer)
target_compile_definitions(test_dds_faults PRIVATE SWARMSIM_ROGUE_EXE="$<TARGET_FILE:rogue_writer>")

# Separate hosts as two network namespaces joined by a veth pair (root only, else skipped with 77).
add_executable(test_dds_netns test_dds_netns.cpp)
target_link_libraries(test_dds_netns PRIVATE Catch2::Catch2 nlohmann_json::nlohmann_json)
target_compile_definitions(test_dds_netns PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${SWARMSIM_DDS_EXES})
add_dependencies(test_dds_netns swarm swarm_plant swarm_agent)
add_test(NAME test_dds_netns COMMAND test_dds_netns)
set_tests_properties(test_dds_netns PROPERTIES LABELS dds SKIP_RETURN_CODE 77 TIMEOUT 300)
