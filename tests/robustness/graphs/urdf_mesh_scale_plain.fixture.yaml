# The arm's mesh at scale 1: the figures the mirrored fixture must match (measured: 300 triangles, 0.2762 m2,
# 5520 points). The flange and world links declare no geometry, which is normal.
graph: urdf_mesh_scale_plain.yaml
expect:
  metrics:
    model.triangles: {equals: 300}
    model.points: {equals: 5520}
    model.area: {near: 0.27622, tol: 1.0e-4}
