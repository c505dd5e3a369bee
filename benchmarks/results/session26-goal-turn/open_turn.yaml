# Session 26 diagnostic: crowd_turn without its obstacles, where an orbit round the goal is stable.
# Every robot starts facing anywhere with its goal 0.4-1.5 m away, and every respawn draws such a pair
# again, so a goal beside the robot, inside its full-speed turning circle (V_MAX / W_MAX = 0.67 m), is
# met all the time. Comb1's own worlds never start a robot near its goal (min_goal_distance 3 m, or facing
# it on the circle), which is where session 25 found every method circling its goal.
name: open_turn
description: "diagnostic (session 26): an empty walled 9 m room, 8 robots with goals 0.4-1.5 m away at any bearing"
time_limit: 40.0
bounds: [-4.5, -4.5, 4.5, 4.5]
boundary_walls: true
robots:
  placement: random
  count: 8
  start_region: [-4.1, -4.1, 4.1, 4.1]
  goal_region: [-4.1, -4.1, 4.1, 4.1]
  min_separation: 0.8
  min_goal_distance: 0.4
  max_goal_distance: 1.5
  obstacle_clearance: 0.15
  heading: random
