# The dynamics (3.76): invariants, an independent model, ground contact, saturation.
swarmsim_add_test(test_plant_dynamics
  SOURCES test_rigid_body.cpp test_ground.cpp
  LIBS swarmsim_plant
  LABELS unit)
