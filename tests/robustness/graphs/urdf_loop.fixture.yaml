# base -> a -> b -> a: urdfdom accepts it (it keeps a's last parent); the loop is refused at the second parent joint.
graph: urdf_loop.yaml
expect:
  exit: 1
  error_contains: "data/loop.urdf: line 14: joint 'j3': link 'a' is already the child of joint 'j1': a kinematic loop (a URDF is a tree, every link has one parent)"
