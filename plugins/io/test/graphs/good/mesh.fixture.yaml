graph: mesh.yaml
expect:
  metrics:
    read.vertices: {equals: 24}
    read.triangles: {equals: 12}
    read.area_m2: {near: 24.0, tol: 1.0e-9}
    stl.triangles: {equals: 12}
  files: [cube.obj, cube.stl]
