# Thesis §4.2.2 "Obstacle avoidance with virtual drone", k5 = 0 (Figures 4.4, 4.5, Table 4.3):
# drone 1 steps to rho_1,r = [1 0 1.5] past a virtual drone fixed exactly above its start.
# Frames: W and F are NED, positions in metres; an altitude h is z = -h, so 1.5 m up is z = -1.5.
# Thesis simulation: min(d_12) = 0.3360 m, the drone passes the virtual one closely.
name: virtual-k5-0
duration: 17.055          # [s] Delta t of Table 4.3 for k5 = 0
control_rate: 200         # [Hz] thesis control and sample rate
plant_rate: 1000          # [Hz] RK4 substeps, 5 per control tick
collision_radius: 0.09    # [m] Parrot Mambo body about 0.18 x 0.18 m (thesis 4.1)
seed: 1                   # no random element here (ideal links); kept explicit
feedforward: agent        # derivatives from what the agent has (docs/THESIS_NOTES.md, "The feedforward")
formation:
  rho_f: [0, 0, 0]        # [m] F = W: references below are W positions
  attitude_rpy: [0, 0, 0] # [rad]
  omega_f: [0, 0, 0]      # [rad/s]
defaults:
  # k1 = 3 k2 = k3 = 3 k4 = 3 (§4.2.2): kp = 3, kv = 1 for every agent; k5 = 0 here.
  gains: {kp: 3, kv: 1, k_avoid: 0}
  # (4.14): K_w = 30 J, K_R = 70 J, k_1i = 0.9, k_2i = 1.0, k_3i = 1.1.
  attitude: {k_w: 30, k_R: 70, k_att: [0.9, 1.0, 1.1]}
  # Parrot Mambo (thesis 4.1): m = 0.068 kg, J = diag(0.069, 0.0775, 0.150) 1e-3 kg m^2.
  body: {mass: 0.068, inertia: [0.069e-3, 0.0775e-3, 0.150e-3]}
drones:
  - id: 1
    kind: flying
    reference: [1, 0, -1.5]   # [m] F (= W): rho_1,r = [1 0 1.5], altitude 1.5 m
    start:
      position: [0, 0.01, 0]  # [m] W, on the ground; the 0.01 m y offset of step-single.yaml
      velocity: [0, 0, 0]
      attitude_rpy: [0, 0, 0]
      angular_velocity: [0, 0, 0]
  - id: 2
    kind: virtual             # fixed in space: k5 = 0 in its own law (3.91d), no start
    # "In the simulated situation, the drone is placed at rho_v = [0 0 1]" (altitude 1 m), right
    # above drone 1's start (the experiment used 1.5 m).
    reference: [0, 0, -1]     # [m] F (= W)
links:
  default: ideal          # the thesis's simulations have no channel
expect:
  # Thesis 4.2.2: min(d_12) = 0.3360 m in simulation, no collision; at least that less the ~10 % by
  # which our plant's step differs from the thesis's (docs/VALIDATION.md, Tables 4.1, 4.3).
  collision: false
  min_distance_at_least: 0.302
  # Converged: near rest (3.132) is p_e'' = -kp p_e - kv p_e' (kp = 3, kv = 1), poles -0.5 +- 1.66j,
  # so |p_e| <= 1.05 |p_e(0)| e^(-t/2): below 1e-3 m by the end; 0.01 m leaves room for the attitude loop.
  final_position_error_below: 0.01
