# Four robots in a column, 1 m at 0.1 m/s: a short realtime run in which one
# agent is paused (tests/system/test_faults.cpp). Robot 4 drives last, so a
# wreck of it stands in nobody's way.
name: stall-column
dt: 0.05
time_limit: 60

troops:
  - id: 1
    robots: [1, 2, 3, 4]
    start: {x: 0, y: 0, heading: 0}
    target: {x: 1, y: 0}
    cruise_speed: 0.1
    formation:
      shape: column
      spacing: 0.12
