# The paper's second experiment: same direction (alpha = 0). Troop 2
# (6 robots, 0.10 m/s) comes from behind, faster, and has priority; troop 1
# (6 robots, 0.05 m/s) opens with a small sigma to let it through, then
# closes up behind it. Schema: docs/scenario.md.
name: paper-same-direction-6x6
dt: 0.05
time_limit: 150
strategy: lorenz

troops:
  - id: 1
    robots: [1, 2, 3, 4, 5, 6]
    start: {x: -0.4000, y: 0.0000}
    target: {x: 2.2000, y: 0.0000}
    cruise_speed: 0.05
    formation: {shape: wedge, spacing: 0.12}
  - id: 2
    robots: [7, 8, 9, 10, 11, 12]
    start: {x: -1.6000, y: 0.0000}
    target: {x: 3.2000, y: 0.0000}
    cruise_speed: 0.1
    formation: {shape: wedge, spacing: 0.12}
