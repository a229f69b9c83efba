# Ours, for the fault tests (docs/FAULTS.md): three drones hover 1.5 m up at the corners of a
# triangle of circumradius 0.6 m (side 1.04 m), each at the reference above its start point, with
# repulsion on (k_avoid = 0.3). When one agent is lost its drone falls (the plant's policy) and the
# other two must keep their places. Frames NED; altitude h is z = -h. Printed with 12 decimals.
name: trio-hover
duration: 30              # [s] long enough that a fault injected at a wall-clock moment lands mid-run
control_rate: 200         # [Hz]
plant_rate: 1000          # [Hz]
collision_radius: 0.09    # [m]
seed: 1
feedforward: agent
faults:
  lease: 0.5              # [s] DDS liveliness lease and deadline of the per-tick topics (wall clock)
  command_hold: 0.1       # [s] the plant holds a lost agent's last command this long, then motors off
formation:
  rho_f: [0, 0, -1.5]
  attitude_rpy: [0, 0, 0]
  omega_f: [0, 0, 0]
defaults:
  gains: {kp: 3, kv: 1, k_avoid: 0.3}
  attitude: {k_w: 30, k_R: 70, k_att: [0.9, 1.0, 1.1]}
  body: {mass: 0.068, inertia: [0.069e-3, 0.0775e-3, 0.150e-3]}
drones:
  - id: 1
    kind: flying
    reference: [0.600000000000, 0.000000000000, 0]  # [m] F: above its start
    start:
      position: [0.600000000000, 0.000000000000, 0]  # [m] W, on the ground
      velocity: [0, 0, 0]
      attitude_rpy: [0, 0, 0]
      angular_velocity: [0, 0, 0]
  - id: 2
    kind: flying
    reference: [-0.300000000000, 0.519615242271, 0]  # [m] F: above its start
    start:
      position: [-0.300000000000, 0.519615242271, 0]  # [m] W, on the ground
      velocity: [0, 0, 0]
      attitude_rpy: [0, 0, 0]
      angular_velocity: [0, 0, 0]
  - id: 3
    kind: flying
    reference: [-0.300000000000, -0.519615242271, 0]  # [m] F: above its start
    start:
      position: [-0.300000000000, -0.519615242271, 0]  # [m] W, on the ground
      velocity: [0, 0, 0]
      attitude_rpy: [0, 0, 0]
      angular_velocity: [0, 0, 0]
links:
  default: ideal
