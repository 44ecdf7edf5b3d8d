# Four troops meet at a crossroads, as in figure 4 of the paper: from the
# west, south, east and north, each straight across through the centre to
# the opposite side: one risk cluster of four troops, the case a coordinator
# arbitrates (coordinator: auto runs one for more than two troops). Equal
# distances and energies would leave the priority factor f
# (docs/method.md "Priority") to a tie on troop ids; the speeds (0.10
# down to 0.085 m/s) differ a little so that they do not. Schema:
# docs/scenario.md.
name: four-way
dt: 0.05
time_limit: 150
strategy: lorenz

troops:
  - id: 1  # from the west
    robots: [101, 102, 103]
    start: {x: -1.5000, y: 0.0000}
    target: {x: 1.5000, y: 0.0000}
    cruise_speed: 0.1
    formation: {shape: wedge, spacing: 0.12}
  - id: 2  # from the south
    robots: [201, 202, 203]
    start: {x: 0.0000, y: -1.5000}
    target: {x: 0.0000, y: 1.5000}
    cruise_speed: 0.095
    formation: {shape: wedge, spacing: 0.12}
  - id: 3  # from the east
    robots: [301, 302, 303]
    start: {x: 1.5000, y: 0.0000}
    target: {x: -1.5000, y: 0.0000}
    cruise_speed: 0.09
    formation: {shape: wedge, spacing: 0.12}
  - id: 4  # from the north
    robots: [401, 402, 403]
    start: {x: 0.0000, y: 1.5000}
    target: {x: 0.0000, y: -1.5000}
    cruise_speed: 0.085
    formation: {shape: wedge, spacing: 0.12}
