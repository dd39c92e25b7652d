# A robot work cell after the paper's Fig. 1 and Sec. IV-B: a table in front of the robot with the 20x20x30 cm
# cuboid at its front left, a can, and a thin diagonal bar (the edge case padding was made for).
name: demo_cell
floor: {size: [5, 5], center: [0.5, 0], thickness: 0.05}
walls: {height: 2.5, thickness: 0.1, sides: [x_max, y_max]}
tables:
  - {name: table, position: [0.9, 0, 0], size: [1.2, 0.8, 0.75], top_thickness: 0.04, leg_width: 0.05}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.5, 0.25, 0], on: table, yaw: 15}
  - {name: can, type: cylinder, radius: 0.06, height: 0.25, position: [1.25, -0.2, 0], on: table}
  - {name: bar, type: bar, from: [0.45, -0.3, 0.02], to: [1.3, 0.3, 0.35], width: 0.03, on: table}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-0.9, 1.3, 0], yaw: -10}
robot: {position: [0, 0, 0], yaw: 0}
