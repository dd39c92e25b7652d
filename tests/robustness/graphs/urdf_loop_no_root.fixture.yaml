# a -> b -> a with nothing else: no link is left without a parent, and urdfdom says so.
graph: urdf_loop_no_root.yaml
expect:
  exit: 1
  error_contains: "data/loop_no_root.urdf: not a valid URDF: urdfdom: Failed to find root link: No root link found. The robot xml is not a valid tree."
