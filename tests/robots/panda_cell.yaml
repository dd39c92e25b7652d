# A small cell for the Panda (tests/data/robots, root panda_link0): the robot on the floor, a table in front of
# it with a box on it, a wall behind. Small so the session renders in a second or two.
name: panda_cell
floor: {size: [4, 4], center: [0.3, 0], thickness: 0.05}
walls: {height: 2.0, thickness: 0.1, sides: [x_max]}
tables:
  - {name: table, position: [0.8, 0, 0], size: [0.6, 0.8, 0.45], top_thickness: 0.04, leg_width: 0.05}
objects:
  - {name: box, type: box, size: [0.2, 0.2, 0.25], position: [0.8, 0.2, 0], on: table, yaw: 20}
robot: {position: [0, 0, 0], yaw: 0}
