# Ours, for the link record and the viewer (docs/VIEW.md): the thesis's k5 = 0.5 crossing
# (scenarios/thesis/crossing-k5-0.5.yaml) for 8 s, with one scheduled 2 s outage of link 1 -> 2
# at t = 3 s, while the drones pass each other. The link is otherwise ideal (no delay), best
# effort, stale policy hold: for [3 s, 5 s) drone 2 reads drone 1's sample of t = 2.995 s, aged
# 5 ms to 2.005 s, and the 400 samples sent meanwhile are lost. Run it with --link-record and
# `swarm view` the result: the timeline shows the hole on lane 1 -> 2.
# Frames: W and F are NED, positions in metres; an altitude h is z = -h.
name: crossing-outage
duration: 8               # [s]
control_rate: 200         # [Hz]
plant_rate: 1000          # [Hz]
collision_radius: 0.09    # [m]
seed: 1
feedforward: agent
formation:
  rho_f: [0, 0, -1.5]     # [m] W: 1.5 m above the origin
  attitude_rpy: [0, 0, 0] # [rad] R_f = I
  omega_f: [0, 0, 0]      # [rad/s]
defaults:
  gains: {kp: 3, kv: 1, k_avoid: 0.5}
  attitude: {k_w: 30, k_R: 70, k_att: [0.9, 1.0, 1.1]}
  body: {mass: 0.068, inertia: [0.069e-3, 0.0775e-3, 0.150e-3]}
drones:
  - id: 1
    kind: flying
    reference: [-0.5, 0, 0]   # [m] F
    start:
      position: [0.1375, -0.010, 0]   # [m] W, on the ground
      velocity: [0, 0, 0]
      attitude_rpy: [0, 0, 0]
      angular_velocity: [0, 0, 0]
  - id: 2
    kind: flying
    reference: [0.5, 0, 0]    # [m] F
    start:
      position: [-0.1375, 0.010, 0]   # [m] W, on the ground
      velocity: [0, 0, 0]
      attitude_rpy: [0, 0, 0]
      angular_velocity: [0, 0, 0]
links:
  default: ideal
  overrides:
    - {from: 1, to: 2, mode: best_effort, stale: hold, dropouts: [{at: 3, duration: 2}]}
