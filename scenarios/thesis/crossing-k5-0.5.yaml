# Thesis §4.3 "Results", k5 = 0.5 (Figure 4.18a, Table 4.4): two drones start close together on
# the ground and must swap sides; the repulsion keeps them apart.
# Thesis simulation: min(d_12) = 0.2757 m = d_12(0): they never get closer than they started.
# Frames: W and F are NED, positions in metres; an altitude h is z = -h, so 1.5 m up is z = -1.5.
name: crossing-k5-0.5
duration: 26.49           # [s] the larger Delta t of Table 4.4 (drone 2's; drone 1's is 23.82)
control_rate: 200         # [Hz] thesis control and sample rate
plant_rate: 1000          # [Hz] RK4 substeps, 5 per control tick
collision_radius: 0.09    # [m] Parrot Mambo body about 0.18 x 0.18 m (thesis 4.1)
seed: 1                   # no random element here (ideal links); kept explicit
feedforward: agent        # derivatives from what the agent has (docs/THESIS_NOTES.md, "The feedforward")
formation:
  rho_f: [0, 0, -1.5]     # [m] W: "1.5 meters above the origin", rho_f = [0 0 1.5] (§4.3)
  attitude_rpy: [0, 0, 0] # [rad] R_f = I
  omega_f: [0, 0, 0]      # [rad/s] constant formation
defaults:
  # k1 = 3 k2 = k3 = 3 k4 = 3 with k5 = 0.5 (§4.3): kp = 3, kv = 1, k_avoid = 0.5 on both drones.
  gains: {kp: 3, kv: 1, k_avoid: 0.5}
  # (4.14): K_w = 30 J, K_R = 70 J, k_1i = 0.9, k_2i = 1.0, k_3i = 1.1.
  attitude: {k_w: 30, k_R: 70, k_att: [0.9, 1.0, 1.1]}
  # Parrot Mambo (thesis 4.1): m = 0.068 kg, J = diag(0.069, 0.0775, 0.150) 1e-3 kg m^2.
  body: {mass: 0.068, inertia: [0.069e-3, 0.0775e-3, 0.150e-3]}
drones:
  # p_1,r = -p_2,r = [-0.5 0 0] in F. Starts rho_1(t0) = -rho_2(t0) = [0.1375 -.010] with the
  # small y disturbance of the simulation; the thesis's vector lost its z, which is 0 (on the
  # ground): then d_12(0) = 2 sqrt(0.1375^2 + 0.01^2) = 0.2757 m, the thesis's min(d_12) for
  # k5 = 0.5 (docs/THESIS_NOTES.md, errata).
  - id: 1
    kind: flying
    reference: [-0.5, 0, 0]   # [m] F: 0.5 m along -x at 1.5 m altitude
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
  default: ideal          # the thesis's simulations have no channel
expect:
  # Thesis 4.3: min(d_12) = 0.2757 m = d_12(t_0) in simulation (0.275 m in the experiment): the
  # drones never come closer than they started, so no collision.
  collision: false
  min_distance_at_least: 0.2757
  # Converged: near rest (3.132) is p_e'' = -kp p_e - kv p_e' (kp = 3, kv = 1), poles -0.5 +- 1.66j,
  # so |p_e| <= 1.05 |p_e(0)| e^(-t/2): below 1e-3 m by the end; 0.01 m leaves room for the attitude loop.
  final_position_error_below: 0.01
