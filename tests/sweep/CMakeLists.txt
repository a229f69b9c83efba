swarmsim_add_test(test_sweep
  SOURCES grid_test.cpp keys_test.cpp stats_test.cpp pool_test.cpp margin_test.cpp override_ids_test.cpp
  LIBS swarmsim_sweep
  LABELS sweep)
