# The paper's first experiment: two troops meet head-on (alpha = pi).
# Troop 2 (6 robots, 0.10 m/s) is faster, so it has priority (larger f);
# troop 1 (6 robots, 0.08 m/s) splits in two along mirrored Lorenz paths
# around it and reunifies behind it. Schema: docs/scenario.md.
name: paper-head-on-6x6
dt: 0.05
time_limit: 150
strategy: lorenz

troops:
  - id: 1
    robots: [1, 2, 3, 4, 5, 6]
    start: {x: -1.2000, y: 0.0000}
    target: {x: 1.4000, y: 0.0000}
    cruise_speed: 0.08
    formation: {shape: wedge, spacing: 0.12}
  - id: 2
    robots: [7, 8, 9, 10, 11, 12]
    start: {x: 1.2000, y: 0.0000}
    target: {x: -1.4000, y: 0.0000}
    cruise_speed: 0.1
    formation: {shape: wedge, spacing: 0.12}
