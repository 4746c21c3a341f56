# Cross-country driving with a map-based planner (launch/cross_country.launch): the demo's
# behaviors (config/demo.yaml: obstacle avoidance, limit turn, goal seeking) plus the D*
# Lite planner behavior `dstar` on the turn arbiter (paper, sec. 2.2 and Figure 6: it votes
# on each turn by the cost-to-goal a fixed distance ahead along the arc). Goal seeking
# still sets the speed; dstar's turn votes outweigh its straight-at-the-goal pull, so the
# vehicle detours around traps such as the cul-de-sac. `ompl` (the OMPL planner behavior,
# cross_country.launch planner:=ompl) takes dstar's place with the same weight; a listed
# behavior that is not started never votes and does not count.
# Every parameter is documented in the damn_arbiter, damn_behaviors and damn_planners READMEs.
turn_arbiter:
  space: turn
  min: -0.2
  max: 0.2
  count: 81
  rate: 10.0
  smoothing_sigma: 0.01
  vote_timeout: 1.0
  behaviors:
    obstacle_avoidance: {weight: 0.75, veto: true, safety: true, required: true}
    limit_turn:         {weight: 0.1, veto: true, safety: true}
    geofence:           {weight: 0.25, veto: true}
    goal_seeking:       {weight: 0.25}
    teleoperation:      {weight: 0.25}
    dstar:              {weight: 0.6}
    ompl:               {weight: 0.6}
speed_arbiter:
  space: speed
  min: -1.0        # m/s; negative = backing up (out of dead ends: damn_behaviors back_up)
  max: 5.0
  count: 61
  rate: 10.0
  smoothing_sigma: 0.1
  vote_timeout: 1.0
  behaviors:
    geofence:           {weight: 0.25, veto: true}
    obstacle_avoidance: {weight: 0.75, veto: true, safety: true, required: true}
    limit_turn:         {weight: 0.1, veto: true, safety: true}
    goal_seeking:       {weight: 0.25, required: true}  # no mission, no motion: the vehicle stops while goal seeking is gone
    teleoperation:      {weight: 0.25}
    move_base:          {weight: 0.0, veto: true}  # the move_base server's stop after a goal ends (damn_behaviors README)
command_mux:
  state_timeout: 0.5
obstacle_avoidance:
  rate: 10.0
  horizon: 20.0          # m of arc evaluated
  margin: 0.3            # m clearance around the footprint
  decel: 2.0             # m/s^2 assumed for the stopping distance
  memory: {max_age: 30.0, radius: 40.0}
  geofence: true         # the world's extent counts as obstacles (backing up sees it)
limit_turn:
  rate: 10.0
  max_lateral_accel: 2.0
goal_seeking:
  rate: 5.0
  cruise_speed: 3.0
  arrival_radius: 3.0
dstar:
  rate: 2.0              # Hz, a deliberative behavior
  resolution: 0.25       # m per cell; no origin/width/height: 8.2 km square centred on the first pose, tiled
  half_width: 1.0        # m, vehicle half-width ...
  margin: 0.3            # m ... plus margin = lethal inflation around obstacles
  cost_radius: 2.0       # m beyond the inflation over which the cost falls to 0
  cost_weight: 4.0       # multiplier 1 + cost_weight at the inflation edge
  lookahead: 10.0        # m along each arc to the voted point (Figure 6)
  min_cost_range: 3.0    # m, cost spread that maps onto the full vote range
  arrival_radius: 3.0    # m, as goal_seeking
  max_range: 40.0        # m of lidar range used
ompl:
  rate: 4.0              # Hz: pure pursuit on the current path; OMPL plans on its own thread when needed
  resolution: 0.25       # m per cell; the grid as dstar's
  half_width: 1.0
  margin: 0.3
  turning_radius: 5.0    # m (1 / 0.2, the turn space's limit)
  planner: rrtstar       # within plan_time, plain RRT for fallback_time if it found no path
  plan_time: 0.2         # s (wall; 4x that in sim time at real_time_factor 4), RRT* improving the first solution
  fallback_time: 0.1     # s (wall) of plain RRT when RRT* found no exact solution
  lookahead: 5.0         # m along the path to the pursued point
  veto_distance: 6.0     # m of each turn arc checked for lethal cells
  arrival_radius: 3.0    # m
  max_range: 40.0        # m
mode_manager:
  modes:
    oa75: {turn: {obstacle_avoidance: 0.75, goal_seeking: 0.25}, speed: {obstacle_avoidance: 0.75, goal_seeking: 0.25}}
    oa90: {turn: {obstacle_avoidance: 0.9, goal_seeking: 0.1}, speed: {obstacle_avoidance: 0.9, goal_seeking: 0.1}}
