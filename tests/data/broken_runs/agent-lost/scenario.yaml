# Scenario as run: every default explicit. Units SI; positions NED [m] (altitude h is z = -h).
# Read from: /work/wt/verdict/scenarios/faults/trio-hover.yaml
name: "trio-hover"
duration: 30  # [s]
control_rate: 200  # [Hz]
plant_rate: 1000  # [Hz]
collision_radius: 0.09  # [m]
seed: 1
feedforward: agent
# actuator_limits: none (the unsaturated law)
faults: {lease: 0.5, command_hold: 0.1}  # [s] wall, [s] sim
# law: the thesis's (3.132), repulsion between the centres, no saturation
# takeoff: none (every axis tracks the reference from t = 0)
# motors: none (the command is applied at once)
# gusts: none
formation:
  rho_f: [0, 0, -1.5]  # [m] W
  attitude_rpy: [0, 0, 0]  # [rad]
  omega_f: [0, 0, 0]  # [rad/s] F
drones:
  - id: 1
    kind: flying
    reference: [0.6, 0, 0]  # [m] F
    start:
      position: [0.6, 0, 0]  # [m] W
      velocity: [0, 0, 0]  # [m/s] W
      attitude_rpy: [0, 0, 0]  # [rad]
      angular_velocity: [0, 0, 0]  # [rad/s] B
    gains: {kp: 3, kv: 1, k_avoid: 0.3}
    attitude: {k_w: 30, k_R: 70, k_att: [0.9, 1, 1.1]}
    body: {mass: 0.068, inertia: [6.9e-05, 7.75e-05, 0.00015], max_thrust: 1.3066}  # [kg], [kg m^2], [N]
  - id: 2
    kind: flying
    reference: [-0.3, 0.519615242271, 0]  # [m] F
    start:
      position: [-0.3, 0.519615242271, 0]  # [m] W
      velocity: [0, 0, 0]  # [m/s] W
      attitude_rpy: [0, 0, 0]  # [rad]
      angular_velocity: [0, 0, 0]  # [rad/s] B
    gains: {kp: 3, kv: 1, k_avoid: 0.3}
    attitude: {k_w: 30, k_R: 70, k_att: [0.9, 1, 1.1]}
    body: {mass: 0.068, inertia: [6.9e-05, 7.75e-05, 0.00015], max_thrust: 1.3066}  # [kg], [kg m^2], [N]
  - id: 3
    kind: flying
    reference: [-0.3, -0.519615242271, 0]  # [m] F
    start:
      position: [-0.3, -0.519615242271, 0]  # [m] W
      velocity: [0, 0, 0]  # [m/s] W
      attitude_rpy: [0, 0, 0]  # [rad]
      angular_velocity: [0, 0, 0]  # [rad/s] B
    gains: {kp: 3, kv: 1, k_avoid: 0.3}
    attitude: {k_w: 30, k_R: 70, k_att: [0.9, 1, 1.1]}
    body: {mass: 0.068, inertia: [6.9e-05, 7.75e-05, 0.00015], max_thrust: 1.3066}  # [kg], [kg m^2], [N]
links:
  default:
    preset: ideal
    mode: best_effort
    delay: 0  # [s]
    jitter: {dist: none}
    drift: 0
    loss: 0
    burst: {p_good_to_bad: 0, p_bad_to_good: 0, loss_in_good: 0, loss_in_bad: 0}
    startup: {duration: 0, loss: 0}
    dropouts: []
    random_dropouts: {rate: 0, mean_duration: 0}
    service_rate: 0  # [1/s]
    backlog: 0  # [s]
    rto: 0.2  # [s]
    quantisation: {p_lsb: 0, v_lsb: 0}
    stale: hold
    initial: preroll
    range: 0  # [m], 0 = unlimited
    send_every: 1  # [ticks]
