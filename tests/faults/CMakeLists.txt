# Faults and hostile input (label faults): the scenario fuzzer, the command lines' errors, runs that
# cannot fit the machine or were killed, and signals to a dds run. The long variants (label faults-long) run the full counts; scripts/test.sh
# leaves them out: `ctest --test-dir build -L faults-long` runs them.
# Process helpers come from tests/dds (dds_test_support.hpp). DDS domains: 57 test_cli_errors (its nodes
# fail before DDS), 58..79 test_signal_teardown.
set(SWARMSIM_FAULT_EXES SWARMSIM_SWARM_EXE="$<TARGET_FILE:swarm>" SWARMSIM_PLANT_EXE="$<TARGET_FILE:swarm_plant>"
                        SWARMSIM_AGENT_EXE="$<TARGET_FILE:swarm_agent>")
foreach(t scenario_fuzz cli_errors signal_teardown run_resources)
  swarmsim_add_test(test_${t} SOURCES test_${t}.cpp LIBS nlohmann_json::nlohmann_json LABELS faults)
  target_compile_definitions(test_${t} PRIVATE ${SWARMSIM_FAULT_EXES})
  target_include_directories(test_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
  add_dependencies(test_${t} swarm swarm_plant swarm_agent)
endforeach()
set_tests_properties(test_scenario_fuzz PROPERTIES ENVIRONMENT SWARMSIM_FUZZ_CASES=150 TIMEOUT 240)
set_tests_properties(test_cli_errors test_run_resources PROPERTIES TIMEOUT 120)
set_tests_properties(test_signal_teardown PROPERTIES ENVIRONMENT SWARMSIM_SIGNAL_RUNS=5 TIMEOUT 300)

add_test(NAME test_scenario_fuzz_long COMMAND test_scenario_fuzz)
set_tests_properties(test_scenario_fuzz_long PROPERTIES LABELS faults-long ENVIRONMENT SWARMSIM_FUZZ_CASES=1000
                                                        TIMEOUT 1200)
add_test(NAME test_signal_teardown_long COMMAND test_signal_teardown)
set_tests_properties(test_signal_teardown_long PROPERTIES LABELS faults-long ENVIRONMENT SWARMSIM_SIGNAL_RUNS=20
                                                          TIMEOUT 900)
# The signal moment is drawn from a whole run's measured wall length: alone, so that length holds for the others.
set_tests_properties(test_signal_teardown test_signal_teardown_long PROPERTIES RUN_SERIAL TRUE)
