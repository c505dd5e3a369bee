# Training scenario of Comb1 and Comb2 (paper Fig. 3a, the crowd): robots with random starts and goals among
# random obstacles. The paper fixes neither the counts nor the area; ours: `crowd` (8 robots, 16 obstacles in
# a walled 9 m x 9 m room) plus 3 random wall pieces 1.6-3 m long. Session 6: with the wall pieces the Comb1
# log map learnt the corridor (Env. e Ar 0.007 -> 0.783) and the Comb2 log map stopped waiting at the narrow
# channel (Env. a 0.557 -> 0.680), at the cost of more collisions (docs/decisions.md). No test scenario is
# used in training.
name: crowd_walls12
description: "trial: crowd_walls with 12 robots instead of 8 (session 22)"
time_limit: 40.0
bounds: [-4.5, -4.5, 4.5, 4.5]
boundary_walls: true
random_obstacles:
  - count: 3                   # wall pieces first (large discs place best in an empty room)
    shapes: {circle: 0, rectangle: 1, polygon: 0}
    size: [0.8, 1.5]           # half-diagonal: 1.6-3 m long
    aspect: [0.06, 0.15]       # 0.1-0.45 m thick
    region: [-2.8, -2.8, 2.8, 2.8]
    clearance: 0.6
    wall_clearance: 0.6
  - count: 16
    size: [0.2, 0.45]          # circumradius (m)
    region: [-3.8, -3.8, 3.8, 3.8]
    clearance: 0.5             # gap between obstacles (m): a robot (0.34 m) always fits between two
robots:
  placement: random
  count: 12
  start_region: [-4.1, -4.1, 4.1, 4.1]
  goal_region: [-4.1, -4.1, 4.1, 4.1]
  min_separation: 0.8
  min_goal_distance: 3.0
  obstacle_clearance: 0.15
  heading: random
