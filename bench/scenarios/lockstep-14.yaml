# Lockstep throughput benchmark: 2 troop(s) of 7 e-puck robots, one agent
# process per robot. Parallel straight routes 2.5 m apart along x (wedges are
# 0.72 m wide, so troops never come within 1.7 m of each other); 1.5 m to go.
# The domain is set by bench/run.sh (--domain). Schema: docs/scenario.md.
name: bench-lockstep-14
dt: 0.05
time_limit: 120
domain: 0

troops:
  - id: 1
    robots: [1, 2, 3, 4, 5, 6, 7]
    start: {x: 0, y: 0, heading: 0}
    target: {x: 1.5, y: 0}
    cruise_speed: 0.08
    formation:
      shape: wedge
      spacing: 0.12
  - id: 2
    robots: [8, 9, 10, 11, 12, 13, 14]
    start: {x: 0, y: 2.5, heading: 0}
    target: {x: 1.5, y: 2.5}
    cruise_speed: 0.08
    formation:
      shape: wedge
      spacing: 0.12
