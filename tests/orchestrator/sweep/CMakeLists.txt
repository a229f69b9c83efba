swarmsim_add_test(test_sweep
  SOURCES test_grid.cpp test_keys.cpp test_stats.cpp test_pool.cpp test_margin.cpp test_override_ids.cpp
          test_set_args.cpp test_sweep_verdict.cpp
  LIBS swarmsim_sweep swarmsim_inproc
  LABELS sweep)
# The `swarm sweep` / `swarm margin` processes (needs the swarm executable).
swarmsim_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LABELS sweep)
add_dependencies(test_sweep_cli swarm)
