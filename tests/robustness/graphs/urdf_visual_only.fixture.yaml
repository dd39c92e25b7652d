# geometry: collision (the default) on a URDF whose links declare only visual geometry: every declared shape
# would be lost and the robot sampled as nothing.
graph: urdf_visual_only.yaml
expect:
  exit: 1
  error: "error: node 'model' (robot.model, urdf_visual_only.yaml:4:9): data/visual_only.urdf: line 7: link 'arm': no link has collision geometry, but 2 declare visual geometry: set robot.model's geometry: visual"
