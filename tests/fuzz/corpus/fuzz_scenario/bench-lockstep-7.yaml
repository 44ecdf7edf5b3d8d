# Lockstep throughput benchmark: 1 troop(s) of 7 e-puck robots, one agent
# process per robot. Parallel straight routes 2.5 m apart along x (wedges are
# 0.72 m wide, so troops never come within 1.7 m of each other); 1.5 m to go.
# The domain is set by bench/run.sh (--domain). Schema: docs/scenario.md
# (the generate section lays the lanes out: troops 1..1, robots 1..7).
name: bench-lockstep-7
dt: 0.05
time_limit: 120

generate:
  - lanes:
      count: 1
      size: 7
      spacing: 2.5
      length: 1.5
      cruise_speed: 0.08
      formation: {shape: wedge, spacing: 0.12}
