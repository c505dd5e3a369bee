# Learning check (issue: trainer): a small crowd - 4 robots, 6 random obstacles in a walled 6 m room.
name: crowd_small
description: "learning check: 4 robots, random starts/goals among 6 random obstacles in a walled 6 m room"
time_limit: 30.0
bounds: [-3.0, -3.0, 3.0, 3.0]
boundary_walls: true
random_obstacles:
  - count: 6
    size: [0.2, 0.4]
    region: [-2.4, -2.4, 2.4, 2.4]
    clearance: 0.6
robots:
  placement: random
  count: 4
  start_region: [-2.6, -2.6, 2.6, 2.6]
  goal_region: [-2.6, -2.6, 2.6, 2.6]
  min_separation: 0.8
  min_goal_distance: 2.0
  obstacle_clearance: 0.15
  heading: random
