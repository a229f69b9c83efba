# The dynamics (3.76): invariants, an independent model, ground contact, saturation; the point masses (3.1), (3.58).
swarmsim_add_test(test_plant_dynamics
  SOURCES test_rigid_body.cpp test_ground.cpp test_point_mass.cpp
  LIBS swarmsim_plant swarmsim_plant_step
  LABELS unit)
# The plant's models (docs/MODELS.md): motor lag, gusts; the plant step with them off.
swarmsim_add_test(test_plant_models
  SOURCES test_plant_models.cpp
  LIBS swarmsim_plant_step swarmsim_plant
  LABELS unit)
