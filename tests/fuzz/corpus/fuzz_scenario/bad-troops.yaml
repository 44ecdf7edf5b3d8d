name: bad
dt: -1
troops:
  - id: 1
    robots: [1, 1]
    start: {x: 0, y: 0}
    target: {x: 0, y: 0}
    cruise_speed: 9
    formation: {shape: hexagon}
  - id: 1
    robots: []
