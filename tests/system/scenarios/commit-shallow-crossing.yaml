# The two-troop sweep's cell a15-r1.0-3x4 (shoal sweep --scenarios): two troops meet at
# 15 degrees, and the commitment holds one of them for a few ticks (docs/method.md
# "Commitment").
name: commit-shallow-crossing
dt: 0.05
time_limit: 90
strategy: lorenz
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: -1.1200000000000001, y: -0, heading: 0}
    target: {x: 1.5800000000000001, y: 0}
    cruise_speed: 0.10000000000000001
    formation: {shape: wedge, spacing: 0.12}
  - id: 2
    robots: [101, 102, 103, 104]
    start: {x: -1.0276707496860429, y: -0.33748011828806657, heading: 0.26179938779914941}
    target: {x: 1.5803289812944419, y: 0.36133130348873949}
    cruise_speed: 0.10000000000000001
    formation: {shape: wedge, spacing: 0.12}
