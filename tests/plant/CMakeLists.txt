# Dynamics library (3.76): invariants, an independent model, ground contact, saturation.
swarmsim_add_test(plant_dynamics_test
  SOURCES rigid_body_test.cpp ground_test.cpp
  LIBS swarmsim_plant
  LABELS unit)
