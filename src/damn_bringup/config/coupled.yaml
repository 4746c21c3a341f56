# launch/coupled.launch (and scenario.launch arbitration:=coupled): the demo's behaviors on
# one coupled arbiter (paper, sec. 2.4: votes on a combination of turn and speed). Obstacle
# avoidance and limit turn vote a turn x speed grid (damn_msgs/VoteGrid on damn/drive/votes);
# goal seeking, the geofence, teleoperation and move_base keep their 1-D votes on damn/turn/votes
# and damn/speed/votes, each the same for every option of the other axis. A behavior that votes
# on both axes apart votes the mean of the two lines (damn_arbiter README, "Coupled arbiter"), so
# each line counts half its weight: goal seeking, the geofence and teleoperation get twice the
# demo's weight here, which keeps the demo's balance on each axis (0.75 : 0.25).
# Every parameter is documented in the damn_arbiter and damn_behaviors READMEs.
coupled_arbiter:
  space: drive
  axes: [turn, speed]
  turn: {min: -0.2, max: 0.2, count: 81, smoothing_sigma: 0.01}   # 1/m
  speed: {min: -1.0, max: 5.0, count: 61, smoothing_sigma: 0.1}   # m/s; negative = backing up
  rate: 10.0
  vote_timeout: 1.0
  behaviors:
    obstacle_avoidance: {weight: 0.75, veto: true, safety: true, required: true}
    limit_turn:         {weight: 0.1, veto: true, safety: true}
    geofence:           {weight: 0.5, veto: true}
    goal_seeking:       {weight: 0.5, required: true}  # no mission, no motion
    teleoperation:      {weight: 0.5}
    move_base:          {weight: 0.0, veto: true}  # the move_base server's stop after a goal ends
command_mux:
  state_timeout: 0.5
obstacle_avoidance:
  coupled_space: drive   # one VoteGrid turn x speed: each arc's speeds judged by its own free distance
  rate: 10.0
  horizon: 20.0          # m of arc evaluated
  margin: 0.3            # m clearance around the footprint
  decel: 2.0             # m/s^2 assumed for the stopping distance
  memory: {max_age: 30.0, radius: 40.0}
  geofence: true         # the world's extent counts as obstacles (backing up sees it)
limit_turn:
  coupled_space: drive   # one VoteGrid: |k| v^2 <= max_lateral_accel per (turn, speed) pair
  rate: 10.0
  max_lateral_accel: 2.0
goal_seeking:
  rate: 5.0
  # 1/m, half the turn range: a narrow hump (the default 0.03) votes the same -1 on every arc
  # more than about 0.07 from pure pursuit's, so when that arc is blocked goal seeking has no
  # say among the free ones (claims batch, damn_behaviors README: 66 of 72 goals, 64 with 0.03).
  turn_width: 0.1
  # m: aim at the point 10 m along the line to the goal (2 sin(bearing) / 10), not at the goal
  # itself, whose arc is almost straight for a far goal abeam. Claims batch (damn_behaviors
  # README): shorter paths (median 84 m against 92) and about twice the steering; as many goals.
  lookahead: 10.0
  cruise_speed: 3.0
  arrival_radius: 3.0
mode_manager:
  # The demo's weight sets on the one coupled arbiter; goal seeking votes two lines (see above).
  modes:
    oa75: {drive: {obstacle_avoidance: 0.75, goal_seeking: 0.5}}
    oa90: {drive: {obstacle_avoidance: 0.9, goal_seeking: 0.2}}
