# A link mesh with scale="0 0 0": refused with the link and the URDF's line (before: accepted without a word,
# the arm dropped and the base alone sampled).
graph: urdf_mesh_scale_zero.yaml
expect:
  exit: 1
  error: "error: node 'model' (robot.model, urdf_mesh_scale_zero.yaml:4:9): data/mesh_scale_zero.urdf: line 7: link 'arm': mesh '../../../data/robots/example-robot-data/robots/panda_description/meshes/collision/link1.stl' has scale (0 0 0): every axis must be finite and non-zero"
