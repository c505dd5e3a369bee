# Session 36 trial scenario for Comb1: crowd_walls12 (the shipped Comb1 crowd) with 16 robots instead of 12
# (same walled 9 m x 9 m room, 16 obstacles, 3 random wall pieces 1.6-3 m long). No test scenario is used.
name: crowd_walls16
description: "session 36 trial (Comb1): crowd_walls with 16 robots instead of 12"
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
  count: 16
  start_region: [-4.1, -4.1, 4.1, 4.1]
  goal_region: [-4.1, -4.1, 4.1, 4.1]
  min_separation: 0.8
  min_goal_distance: 3.0
  obstacle_clearance: 0.15
  heading: random
