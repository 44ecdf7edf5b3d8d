# The paper's third experiment: an oblique meeting, alpha = 5 pi / 4. Troop 2
# (3 robots, 0.10 m/s, heading east) has priority; troop 1 (4 robots,
# 0.08 m/s) comes from the north-east heading south-west and avoids it as
# the Lorenz bypass decides (a split, or one lobe: docs/method.md).
# Schema: docs/scenario.md.
name: paper-oblique
dt: 0.05
time_limit: 150
strategy: lorenz

troops:
  - id: 1
    robots: [1, 2, 3, 4]
    start: {x: 0.8485, y: 0.8485}
    target: {x: -0.9192, y: -0.9192}
    cruise_speed: 0.08
    formation: {shape: wedge, spacing: 0.12}
  - id: 2
    robots: [5, 6, 7]
    start: {x: -1.2000, y: 0.0000}
    target: {x: 1.4000, y: 0.0000}
    cruise_speed: 0.1
    formation: {shape: wedge, spacing: 0.12}
