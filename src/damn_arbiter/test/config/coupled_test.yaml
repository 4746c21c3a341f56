# test/coupled.test: one coupled arbiter (turn 41 x speed 11, smoothing off so that the test can
# re-compute the decision exactly) and the command mux reading it.
coupled_arbiter:
  space: drive
  axes: [turn, speed]
  turn: {min: -0.2, max: 0.2, count: 41, smoothing_sigma: 0.0}
  speed: {min: 0.0, max: 5.0, count: 11, smoothing_sigma: 0.0}
  rate: 10.0
  vote_timeout: 0.5
  behaviors:
    avoid: {weight: 0.6, veto: true, safety: true, required: true}
    goal: {weight: 0.4}
command_mux:
  state_timeout: 0.5
mode_manager:
  modes:
    goal_heavy: {drive: {avoid: 0.1, goal: 0.9}}
