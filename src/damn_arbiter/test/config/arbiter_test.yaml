turn_arbiter:
  space: turn
  min: -0.2
  max: 0.2
  count: 81
  rate: 10.0
  smoothing_sigma: 0.01
  vote_timeout: 0.5
  behaviors:
    a: {weight: 0.8}
    b: {weight: 0.2}
    probe: {weight: 0.0}
speed_arbiter:
  space: speed
  min: 0.0
  max: 5.0
  count: 51
  rate: 10.0
  smoothing_sigma: 0.0
  behaviors:
    cruise: {weight: 1.0, safety: true}
command_mux:
  state_timeout: 0.5
mode_manager:
  modes:
    a_heavy: {turn: {a: 0.9, b: 0.1}}
    b_heavy: {turn: {a: 0.1, b: 0.9}}
