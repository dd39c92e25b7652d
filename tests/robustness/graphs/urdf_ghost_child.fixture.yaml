# A joint whose child link does not exist: urdfdom's own reason, at the joint's line.
graph: urdf_ghost_child.yaml
expect:
  exit: 1
  error_contains: "data/ghost_child.urdf: line 9: not a valid URDF: urdfdom: Failed to build tree: child link [ghost] of joint [j2] not found"
