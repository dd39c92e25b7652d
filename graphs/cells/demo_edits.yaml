# Voxel edits the user made on the headset, in the robot base frame (positions are snapped to the grid). A file
# that names no `frame:` is in the robot's base frame; one that names another frame is refused.
edits:
  - {op: add, at: [1.45, 0.35, 0.9]}                      # a clamp the sensor missed
  - {op: fill_box, min: [1.3, -0.45, 0.76], max: [1.5, -0.3, 0.9]}   # a feeder not yet installed
  - {op: clear_box, min: [0.55, -0.3, 0.76], max: [0.85, 0.0, 0.8]}  # where the gripper sets parts down
