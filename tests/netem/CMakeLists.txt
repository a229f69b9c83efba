# netem: channel models (pure).
swarmsim_add_test(test_netem
  SOURCES test_rng.cpp test_loss.cpp test_delay.cpp test_reliable.cpp test_read_policy.cpp
          test_quantise.cpp test_determinism.cpp test_config.cpp test_presets.cpp
          test_log_histogram.cpp
  LIBS swarmsim_netem
  LABELS netem)
