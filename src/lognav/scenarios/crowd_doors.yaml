# Training scenario (session 14 trial): the crowd (Fig. 3a) in a 9 m x 9 m room split in two by a thin wall
# with two 1.2 m doors. Starts and goals are random over the whole room, so about 60 % of the robots cross,
# and they meet the robots crossing the other way in the doors: passing each other between walls, which
# the Comb1 log map fails (`crowd_walls` 0.63 Ar, standing before walls; session 13). Not a test scenario:
# the test corridor (Env. e) is a 3 m long passage between two rooms, the doors here are 1.2 m gaps in a
# wall 0 m thick, with obstacles in the rooms.
name: crowd_doors
description: "training trial: crowd in a 9 m room split by a wall with two 1.2 m doors (8 robots, 12 obstacles)"
time_limit: 40.0
bounds: [-4.5, -4.5, 4.5, 4.5]
boundary_walls: true
walls:                         # divider at x = 0; doors at y in [-2.6, -1.4] and [1.4, 2.6]
  - [0.0, -4.5, 0.0, -2.6]
  - [0.0, -1.4, 0.0, 1.4]
  - [0.0, 2.6, 0.0, 4.5]
random_obstacles:
  - count: 12
    size: [0.2, 0.45]          # circumradius (m)
    region: [-3.8, -3.8, 3.8, 3.8]
    clearance: 0.5             # gap between obstacles (m): a robot (0.34 m) always fits between two
    wall_clearance: 0.7        # keeps the doors and the room's edge passable
robots:
  placement: random
  count: 8
  start_region: [-4.1, -4.1, 4.1, 4.1]
  goal_region: [-4.1, -4.1, 4.1, 4.1]
  min_separation: 0.8
  min_goal_distance: 3.0
  obstacle_clearance: 0.15
  heading: random
