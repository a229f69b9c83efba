# The Python scripts in scripts/, run on short simulations. Debian's interpreter first: plot.py
# needs Debian's python3-matplotlib; without it the plot test reports SKIPPED (exit 77).
find_program(SWARMSIM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SWARMSIM_PYTHON3 python3)
if(NOT SWARMSIM_PYTHON3)
  message(STATUS "tests/scripts: no python3, script tests not registered")
  return()
endif()

# plot.py writes every figure as a PNG for a 0.5 s run of two drones and a virtual one.
add_test(NAME scripts_plot
         COMMAND ${SWARMSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot.py
                 --swarm $<TARGET_FILE:swarm> --plot ${PROJECT_SOURCE_DIR}/scripts/plot.py)
set_tests_properties(scripts_plot PROPERTIES LABELS scripts SKIP_RETURN_CODE 77)

# validation.py runs every thesis scenario and exits non-zero if a run fails or a value it
# computes from trajectories.csv disagrees with metrics.json; the report goes to the build tree.
add_test(NAME scripts_validation
         COMMAND ${SWARMSIM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/validation.py
                 --swarm $<TARGET_FILE:swarm> --out ${CMAKE_CURRENT_BINARY_DIR}/VALIDATION.md)
set_tests_properties(scripts_validation PROPERTIES LABELS scripts)
