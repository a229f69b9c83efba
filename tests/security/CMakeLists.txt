# DDS-Security tests (label security; docs/SECURITY.md). Domains 130..138 (security_test_support.hpp).
if(NOT (SWARMSIM_WITH_FASTDDS AND SWARMSIM_WITH_CYCLONEDDS))
  message(STATUS "tests/security: needs both DDS vendors, not registered")
  return()
endif()
set(SWARMSIM_SECURITY_EXES SWARMSIM_SWARM_EXE="$<TARGET_FILE:swarm>" SWARMSIM_PLANT_EXE="$<TARGET_FILE:swarm_plant>"
                           SWARMSIM_AGENT_EXE="$<TARGET_FILE:swarm_agent>"
                           SWARMSIM_SECURITY_PEER="$<TARGET_FILE:swarmsim_security_peer>")

# One participant per process (Cyclone 0.10 applies a process's first identity to all of its participants).
add_executable(swarmsim_security_peer security_peer.cpp)
target_link_libraries(swarmsim_security_peer PRIVATE swarmsim_bus CLI11::CLI11 nlohmann_json::nlohmann_json)

swarmsim_add_test(test_security_hostile SOURCES test_security_hostile.cpp LIBS swarmsim_bus nlohmann_json::nlohmann_json LABELS security)
target_compile_definitions(test_security_hostile PRIVATE ${SWARMSIM_SECURITY_EXES})
add_dependencies(test_security_hostile swarmsim_security_peer swarm swarm_plant swarm_agent)
set_tests_properties(test_security_hostile PROPERTIES TIMEOUT 240)

swarmsim_add_test(test_security_run SOURCES test_security_run.cpp LIBS swarmsim_bus nlohmann_json::nlohmann_json LABELS security)
target_compile_definitions(test_security_run PRIVATE ${SWARMSIM_SECURITY_EXES})
add_dependencies(test_security_run swarm swarm_plant swarm_agent)
set_tests_properties(test_security_run PROPERTIES TIMEOUT 300)

swarmsim_add_test(test_security_wire SOURCES test_security_wire.cpp LIBS swarmsim_bus nlohmann_json::nlohmann_json Threads::Threads LABELS security)
target_compile_definitions(test_security_wire PRIVATE ${SWARMSIM_SECURITY_EXES})
add_dependencies(test_security_wire swarmsim_security_peer)
set_tests_properties(test_security_wire PROPERTIES TIMEOUT 200)
