# Test world: one box straight ahead of the start (front face at x = 14), one off to the side.
name: box_ahead
seed: 11
size: [80, 60]
obstacles:
  - {type: box, name: target, pose: [15, 0], size: [2, 6, 2]}
  - {type: cylinder, name: aside, position: [0, 20], radius: 1, height: 2}
start: {x: 0, y: 0, yaw: 0}
goal: {x: 30, y: 20}
