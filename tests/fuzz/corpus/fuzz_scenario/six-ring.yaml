# Six troops evenly spaced on a ring of radius 1.6 m, each heading to the
# diametrically opposite point, so that all six cross the centre: three
# head-on pairs at once, one risk cluster for the coordinator. The speeds
# step down by 0.004 m/s so that no two troops tie for priority (f).
# Schema: docs/scenario.md.
name: six-ring
dt: 0.05
time_limit: 200
strategy: lorenz

troops:
  - id: 1  # at 0 degrees
    robots: [101, 102, 103]
    start: {x: 1.6000, y: 0.0000}
    target: {x: -1.6000, y: 0.0000}
    cruise_speed: 0.1
    formation: {shape: wedge, spacing: 0.12}
  - id: 2  # at 60 degrees
    robots: [201, 202, 203]
    start: {x: 0.8000, y: 1.3856}
    target: {x: -0.8000, y: -1.3856}
    cruise_speed: 0.096
    formation: {shape: wedge, spacing: 0.12}
  - id: 3  # at 120 degrees
    robots: [301, 302, 303]
    start: {x: -0.8000, y: 1.3856}
    target: {x: 0.8000, y: -1.3856}
    cruise_speed: 0.092
    formation: {shape: wedge, spacing: 0.12}
  - id: 4  # at 180 degrees
    robots: [401, 402, 403]
    start: {x: -1.6000, y: 0.0000}
    target: {x: 1.6000, y: 0.0000}
    cruise_speed: 0.088
    formation: {shape: wedge, spacing: 0.12}
  - id: 5  # at 240 degrees
    robots: [501, 502, 503]
    start: {x: -0.8000, y: -1.3856}
    target: {x: 0.8000, y: 1.3856}
    cruise_speed: 0.084
    formation: {shape: wedge, spacing: 0.12}
  - id: 6  # at 300 degrees
    robots: [601, 602, 603]
    start: {x: 0.8000, y: -1.3856}
    target: {x: -0.8000, y: 1.3856}
    cruise_speed: 0.08
    formation: {shape: wedge, spacing: 0.12}
