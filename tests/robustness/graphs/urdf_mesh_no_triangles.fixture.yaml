# A link mesh that loads with no triangle (an OBJ of a line): the link and the URDF's line.
graph: urdf_mesh_no_triangles.yaml
expect:
  exit: 1
  error: "error: node 'model' (robot.model, urdf_mesh_no_triangles.yaml:4:9): data/mesh_no_triangles.urdf: line 7: link 'arm': data/no_triangles.obj: cannot read mesh: No meshes remaining"
