turn_arbiter:
  space: turn
  rate: 10.0
  cycle_on_vote: true
  behaviors:
    bench: {weight: 1.0}
speed_arbiter:
  space: speed
  behaviors:
    bench: {weight: 1.0}
