# Test Env. a, left half (paper Fig. 5a): 6 robots with random starts and goals among 16 random obstacles.
# The paper gives the counts; the 8 m walled room and the sizes are ours (Atd ~5 m as in Table II).
name: env_a_crowd
description: "test a: 6 robots, random starts/goals among 16 random obstacles in a walled 8 m room"
time_limit: 40.0
bounds: [-4.0, -4.0, 4.0, 4.0]
boundary_walls: true
random_obstacles:
  - count: 16
    size: [0.2, 0.45]
    region: [-3.3, -3.3, 3.3, 3.3]
    clearance: 0.5
robots:
  placement: random
  count: 6
  start_region: [-3.6, -3.6, 3.6, 3.6]
  goal_region: [-3.6, -3.6, 3.6, 3.6]
  min_separation: 0.8
  min_goal_distance: 3.0
  obstacle_clearance: 0.15
  heading: random
