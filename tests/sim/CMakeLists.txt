swarmsim_add_test(test_sim SOURCES test_inproc.cpp test_thesis_scenarios.cpp test_results_dir.cpp
                  LIBS swarmsim_sim LABELS sim)
