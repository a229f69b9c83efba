# netem: channel models (pure) and the scenario `links:` section.
swarmsim_add_test(netem_tests
  SOURCES test_rng.cpp test_loss.cpp test_delay.cpp test_reliable.cpp test_read_policy.cpp
          test_quantise.cpp test_determinism.cpp test_config.cpp test_presets.cpp
          test_log_histogram.cpp
  LIBS swarmsim_netem
  LABELS netem)
swarmsim_add_test(netem_links_yaml_tests
  SOURCES test_links_yaml.cpp
  LIBS swarmsim_scenario
  LABELS netem)
