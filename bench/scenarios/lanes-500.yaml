# Lanes benchmark: 10 troops of 50 e-puck robots (500 robots) on parallel
# straight routes 7 m apart along x, all driving the same way; 1.5 m to go,
# so a run ends quickly. A wedge of 50 is 6 m wide and 3 m
# deep (the wedge's diagonal neighbours, 0.17 m apart, keep it connected),
# so troops never come within 1 m of each other.
# The troops never meet: it measures the cost of many robots, not the
# method's decisions. Schema: docs/scenario.md (generate: troops 1..10,
# robots 1..500).
name: bench-lanes-500
dt: 0.05
time_limit: 120

generate:
  - lanes:
      count: 10
      size: 50
      spacing: 7
      length: 1.5
      cruise_speed: 0.08
      formation: {shape: wedge, spacing: 0.12}
