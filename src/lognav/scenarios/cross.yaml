# Test Env. d (paper Fig. 5d): two groups of 4 robots whose paths cross in the centre (west->east and
# south->north), starts and goals random in small regions, no obstacles. Regions ours (Atd ~5 m).
name: cross
description: "test d: 2 groups x 4 robots, west->east and south->north, crossing in the centre"
time_limit: 40.0
bounds: [-4.5, -4.5, 4.5, 4.5]
robots:
  placement: groups
  groups:
    - {count: 4, start_region: [-3.5, -1.5, -2.0, 1.5], goal_region: [2.0, -1.5, 3.5, 1.5]}
    - {count: 4, start_region: [-1.5, -3.5, 1.5, -2.0], goal_region: [-1.5, 2.0, 1.5, 3.5]}
  min_separation: 0.8
  min_goal_distance: 3.0
  heading: toward_goal
  heading_noise: 0.3
