# A joint the URDF does not have is one clear line naming it, and nothing is written.
graph: ur5_unknown_joint.yaml
expect:
  exit: 1
  error_contains: "ur5_robot.urdf: joint 'elbow' does not exist (movable joints: shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint)"
  nothing_written: true
