# Curriculum stage 1 of Comb2 (paper: 'we set further target points as the number of epochs increases'):
# the crowd scenario with goals 1-3 m from the start. Stage 2 is `crowd`.
# The paper fixes neither the counts nor the area; ours: 8 robots, 16 obstacles in a walled 9 m x 9 m room.
name: crowd_near
description: "training stage 1: crowd with goals 1-3 m away; 8 robots, random starts/goals among 16 random obstacles in a walled 9 m room"
time_limit: 40.0
bounds: [-4.5, -4.5, 4.5, 4.5]
boundary_walls: true
random_obstacles:
  - count: 16
    size: [0.2, 0.45]          # circumradius (m)
    region: [-3.8, -3.8, 3.8, 3.8]
    clearance: 0.5             # gap between obstacles (m): a robot (0.34 m) always fits between two
robots:
  placement: random
  count: 8
  start_region: [-4.1, -4.1, 4.1, 4.1]
  goal_region: [-4.1, -4.1, 4.1, 4.1]
  min_separation: 0.8
  min_goal_distance: 1.0
  max_goal_distance: 3.0
  obstacle_clearance: 0.15
  heading: random
