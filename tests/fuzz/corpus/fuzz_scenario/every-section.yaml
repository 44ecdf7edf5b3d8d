name: every-section
dt: 0.05
time_limit: 60
domain: 17
seed: 3
strategy: keep-right
coordinator: on
robot: {body_radius: 0.037, half_axle: 0.0265, wheel_speed_max: 0.129, v_max: 0.12, v_min: 0.02}
control:
  sbc: {a1: 1, a2: 1, d: 0.03}
  frenet: {k1: 1, k2: 2, gamma: 1, theta_a: 0.785398, k_delta: 20}
sensing: {ray_range: 0.10, d_avoid: 0.02}
energy: {p_idle: 0.1, k_m: 5, e0: 18000}
method: {arrive_radius: 0.03, arrive_speed: 0.001, final_gain: 0.5, r_proximity: 0.12}
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: -1.0, y: 0.0, heading: 0.0}
    target: {x: 1.0, y: 0.0}
    cruise_speed: 0.08
    formation:
      shape: custom
      slots: [{l: 0.12, psi: 2.6}, {l: 0.12, psi: -2.6}]
  - id: 2
    robots: [4]
    start: {x: 1.0, y: 0.5}
    target: {x: -1.0, y: 0.5}
    cruise_speed: 0.1
  - id: 3
    robots: [5, 6]
    start: {x: 0.0, y: -1.0}
    target: {x: 0.0, y: 1.0}
    cruise_speed: 0.09
    formation: {shape: column, spacing: 0.12}
