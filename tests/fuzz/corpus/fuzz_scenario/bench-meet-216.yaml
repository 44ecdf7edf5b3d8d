# Meeting swarm: 9 pairs of troops of 12 e-puck robots (216 robots). The two
# troops of a pair start 3 m apart on their own lane, face each other and
# each drives to the other's start, so every pair must get past itself (the
# method of more than two troops: claims, priority, making way). Lanes are
# 5 m apart (head_on_pairs' default): a troop of 12 swings at most 1.6 m off
# its lane, so neighbouring pairs' manoeuvres stay 1.8 m apart.
# Schema: docs/scenario.md (generate: troops 1..18, robots 1..216).
name: bench-meet-216
dt: 0.05
time_limit: 300

generate:
  - head_on_pairs:
      pairs: 9
      size: 12
      gap: 3.0
      cruise_speed: 0.08
      formation: {shape: wedge, spacing: 0.12}
