# Ours: four drones hovering 1.5 m up on the corners of a 1.2 m square swap to the diagonally
# opposite corner, all four paths through the centre (repulsion k_avoid = 0.5), over links that
# delay every sample 0.05 s and lose 5 % of them (the seed decides which).
# Frames: W and F are NED, positions in metres; 1.5 m up is z = -1.5. Drone i (id) starts (W) at
# [0.6 c, 0.6 s, -1.5], hovering, with its reference (F) the opposite corner [-0.6 c, -0.6 s, 0]
# about rho_f; (c, s) = (1, 1), (-1, 1), (-1, -1), (1, -1) for ids 1..4.
name: diagonal-swap4
duration: 10              # [s]
control_rate: 200         # [Hz] thesis control rate
plant_rate: 1000          # [Hz] RK4 substeps
collision_radius: 0.09    # [m] Parrot Mambo (thesis 4.1)
seed: 1                   # the link models' seed
feedforward: agent
formation:
  rho_f: [0, 0, -1.5]     # [m] W: 1.5 m up
  attitude_rpy: [0, 0, 0]
  omega_f: [0, 0, 0]
defaults:
  gains: {kp: 3, kv: 1, k_avoid: 0.5}   # the thesis's kp, kv; ours: k_avoid
drones:
  - id: 1
    reference: [-0.6, -0.6, 0]
    start: {position: [0.6, 0.6, -1.5]}
  - id: 2
    reference: [0.6, -0.6, 0]
    start: {position: [-0.6, 0.6, -1.5]}
  - id: 3
    reference: [0.6, 0.6, 0]
    start: {position: [-0.6, -0.6, -1.5]}
  - id: 4
    reference: [-0.6, 0.6, 0]
    start: {position: [0.6, -0.6, -1.5]}
links:
  default: {delay: 0.05, loss: 0.05}  # [s], probability
