# DDS-Security tests (label security; docs/SECURITY.md). Domains 130..138 and 200..203 (security_test_support.hpp).
# Registered whatever vendors are built: one CTest entry per vendor (Catch tags [fast], [cyclone], [mixed]); an
# entry whose vendor is not built, or (test_security_wire) that has no root, reports SKIPPED with the reason
# (exit 77, tests/support/skip.hpp); in CI a configured vendor or a missing openssl FAILs instead.
set(SWARMSIM_SECURITY_EXES SWARMSIM_SWARM_EXE="$<TARGET_FILE:swarm>" SWARMSIM_PLANT_EXE="$<TARGET_FILE:swarm_plant>"
                           SWARMSIM_AGENT_EXE="$<TARGET_FILE:swarm_agent>"
                           SWARMSIM_SECURITY_PEER="$<TARGET_FILE:swarmsim_security_peer>")

# One participant per process (Cyclone 0.10 applies a process's first identity to all of its participants).
add_executable(swarmsim_security_peer security_peer.cpp)
target_link_libraries(swarmsim_security_peer PRIVATE swarmsim_bus CLI11::CLI11 nlohmann_json::nlohmann_json)

# swarmsim_skip_executable / swarmsim_skip_test: tests/CMakeLists.txt.
foreach(t hostile run wire rules)
  swarmsim_skip_executable(test_security_${t} SOURCES test_security_${t}.cpp
                           LIBS nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(test_security_${t} PRIVATE ${SWARMSIM_SECURITY_EXES})
  add_dependencies(test_security_${t} swarmsim_security_peer swarm swarm_plant swarm_agent)
endforeach()

foreach(vendor fast cyclone)
  swarmsim_skip_test(test_security_run_${vendor} test_security_run ARGS "[${vendor}]" LABELS security TIMEOUT 300)
  # The hostile peers are watched for a window tied to how long the control took to join (wall clock): alone.
  swarmsim_skip_test(test_security_hostile_${vendor} test_security_hostile ARGS "[${vendor}]" LABELS security TIMEOUT 240)
  set_tests_properties(test_security_hostile_${vendor} PROPERTIES RUN_SERIAL TRUE)
  swarmsim_skip_test(test_security_wire_${vendor} test_security_wire ARGS "[${vendor}]" LABELS security TIMEOUT 200)
  swarmsim_skip_test(test_security_rules_${vendor} test_security_rules ARGS "[${vendor}]" LABELS security TIMEOUT 120)
endforeach()
swarmsim_skip_test(test_security_run_mixed test_security_run ARGS "[mixed]" LABELS security TIMEOUT 120)
# Each wire entry captures all of lo: the other's unsecured marker must not be on it meanwhile.
set_tests_properties(test_security_wire_fast test_security_wire_cyclone PROPERTIES RESOURCE_LOCK swarmsim_lo_capture)
