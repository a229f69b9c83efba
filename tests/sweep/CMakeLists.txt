swarmsim_add_test(test_sweep
  SOURCES grid_test.cpp keys_test.cpp stats_test.cpp pool_test.cpp margin_test.cpp override_ids_test.cpp
  LIBS swarmsim_sweep
  LABELS sweep)
# The `swarm sweep` / `swarm margin` processes (needs the swarm executable).
swarmsim_add_test(test_sweep_cli SOURCES sweep_cli_test.cpp LABELS sweep)
add_dependencies(test_sweep_cli swarm)
