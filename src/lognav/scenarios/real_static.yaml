# Real-world set (paper Fig. 9a), in simulation: one robot crosses a 7 m x 4 m lab among static boxes.
name: real_static
description: "real-world set: 1 robot crosses a 7 m x 4 m room among 6 static boxes and a pillar"
time_limit: 40.0
bounds: [-3.5, -2.0, 3.5, 2.0]
boundary_walls: true
obstacles:
  - {shape: rectangle, center: [-1.5, 0.4], size: [0.5, 0.4], angle: 0.3}
  - {shape: rectangle, center: [-0.4, -0.7], size: [0.6, 0.4], angle: -0.2}
  - {shape: circle, center: [0.5, 0.3], radius: 0.25}
  - {shape: rectangle, center: [1.4, -0.3], size: [0.4, 0.4], angle: 0.7}
  - {shape: polygon, vertices: [[1.8, 0.9], [2.4, 0.8], [2.2, 1.4]]}
  - {shape: rectangle, center: [-0.8, 1.3], size: [0.8, 0.3], angle: 0.0}
  - {shape: circle, center: [2.3, -1.2], radius: 0.2}
robots:
  placement: fixed
  starts: [[-3.0, 0.0, 0.0]]
  goals: [[3.0, 0.0]]
