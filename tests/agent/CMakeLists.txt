# Controller library: (3.81), (3.107)-(3.139) against derivations, invariants and differences.
swarmsim_add_test(agent_law_test
  SOURCES thrust_direction_test.cpp reference_test.cpp position_law_test.cpp attitude_law_test.cpp
          controller_test.cpp feedforward_test.cpp
  LIBS swarmsim_agent swarmsim_plant
  LABELS unit)
