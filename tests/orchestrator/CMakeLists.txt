# The inproc backend, results and the thesis scenarios (label sim); sweeps and margins (sweep/).
swarmsim_add_test(test_inproc SOURCES test_inproc.cpp test_thesis_scenarios.cpp test_results_dir.cpp test_sanity.cpp
                  LIBS swarmsim_inproc swarmsim_agent_step swarmsim_plant_step LABELS sim)
add_subdirectory(sweep)
