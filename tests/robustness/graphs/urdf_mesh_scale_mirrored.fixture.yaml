# scale="1 -1 1" mirrors the mesh (URDFs build a left arm from the right one's meshes so): kept, with the same
# triangles, area and points as at scale 1 (measured: 300, 0.2762 m2, 5520).
graph: urdf_mesh_scale_mirrored.yaml
expect:
  metrics:
    model.triangles: {equals: 300}
    model.points: {equals: 5520}
    model.area: {near: 0.27622, tol: 1.0e-4}
