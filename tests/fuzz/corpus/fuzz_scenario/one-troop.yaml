# One troop of seven e-puck robots driving a wedge 2 m along the x axis.
# Schema: docs/scenario.md.
name: one-troop
dt: 0.05          # s per tick
time_limit: 120   # s

troops:
  - id: 1
    robots: [1, 2, 3, 4, 5, 6, 7]   # robot 1 leads
    start: {x: 0, y: 0, heading: 0}
    target: {x: 2, y: 0}
    cruise_speed: 0.08              # m/s
    formation:
      shape: wedge
      spacing: 0.12                 # m between neighbours
