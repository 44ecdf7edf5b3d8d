# Eight troops of three robots drawn from the seed in a 4 m x 4 m arena:
# starts and targets at least 0.5 m clear of other troops, routes of at least
# 1.5 m, each roughly across the centre, so that the troops meet there.
# `shoal run eight-random --seed N` draws another eight. Schema and the
# generator's rules: docs/scenario.md.
name: eight-random
dt: 0.05
time_limit: 240
seed: 1
strategy: lorenz

random_troops:
  count: 8
  robots: 3
  arena: {width: 4.0, height: 4.0}
  cruise_speed: {min: 0.07, max: 0.10}
  spacing: 0.12
