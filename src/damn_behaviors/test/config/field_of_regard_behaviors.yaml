# The field-of-regard arbiter for test/field_of_regard_behaviors.test: the default camera and
# grid, the two field-of-regard behaviors of damn_behaviors.
field_of_regard:
  pan_min: -1.5
  pan_max: 1.5
  pan_count: 31
  tilt_min: 0.15
  tilt_max: 0.95
  tilt_count: 11
  mount_height: 1.5
  h_fov: 1.0
  v_fov: 0.4
  max_range: 12.0
  map_size: 30.0
  sample_spacing: 0.25
  rate: 10.0
  behaviors:
    look_at_goal: {weight: 1.0}
    avoid_impassable: {weight: 1.0}
