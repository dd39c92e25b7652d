# A link mesh whose every triangle has zero area: the link and the URDF's line (before: accepted, the link
# sampled as nothing).
graph: urdf_mesh_no_area.yaml
expect:
  exit: 1
  error: "error: node 'model' (robot.model, urdf_mesh_no_area.yaml:4:9): data/mesh_no_area.urdf: line 7: link 'arm': data/no_area.obj: every one of its 3 triangles has zero area: no surface"
