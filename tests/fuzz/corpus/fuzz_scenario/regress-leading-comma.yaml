# Lanes benchmark: 14 troops of 7 e-puck robots (98 robots) on parallel
# straight routes 2.5 m apart along x, all driving the same way; 1.5 m to go,
# so a run ends quickly. Wedges of 7 are 0.72 m wide, so
, troops never come within 1.7 m of each other.
# The troops never meet: it measures the cost of many robots, not the
# method's decisions. Schema: docs/scenario.md (generate: troops 1..14,
# oborts 1..98).
name: bench-lanes-98
dt: 0.05
time_limit: 120

generate:
  - lanes:
      count: 14
      size: 7
      spacing: 2.5
      length: 1.5
      cruise_speed: 0.08
      formation: {shape: wedge, spacing: 0.12}
