# Ours: six drones hovering 1.5 m up on a 1.2 m hexagon swap to the antipodal corner (repulsion
# k_avoid = 0.3) over links that delay every sample 0.15 s and lose 5 % of them.
# A lost sample is read as zero (the thesis's measured TCP behaviour, stale: zero): the neighbour
# seen at its own reference, which in an antipodal swap is this drone's start. The law's repulsion
# then divides by about zero: the sanity monitor flags flips and thrust beyond the body.
# Frames: W and F are NED, positions in metres; 1.5 m up is z = -1.5. For i = 0..5 (id = i + 1),
# angle a_i = 2 pi i / 6: start (W) [1.2 cos a_i, 1.2 sin a_i, -1.5], hovering; reference (F)
# [1.2 cos(a_i + pi), 1.2 sin(a_i + pi), 0] about rho_f. Values printed with 12 decimals.
name: hexagon-swap-stale-zero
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
  gains: {kp: 3, kv: 1, k_avoid: 0.3}   # the thesis's kp, kv; ours: k_avoid
drones:
  - id: 1
    reference: [-1.2, 0, 0]
    start: {position: [1.2, 0, -1.5]}
  - id: 2
    reference: [-0.6, -1.039230484541, 0]
    start: {position: [0.6, 1.039230484541, -1.5]}
  - id: 3
    reference: [0.6, -1.039230484541, 0]
    start: {position: [-0.6, 1.039230484541, -1.5]}
  - id: 4
    reference: [1.2, 0, 0]
    start: {position: [-1.2, 0, -1.5]}
  - id: 5
    reference: [0.6, 1.039230484541, 0]
    start: {position: [-0.6, -1.039230484541, -1.5]}
  - id: 6
    reference: [-0.6, 1.039230484541, 0]
    start: {position: [0.6, -1.039230484541, -1.5]}
links:
  default: {delay: 0.15, loss: 0.05, stale: zero}  # [s], probability
