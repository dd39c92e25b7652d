cellmap: 1
description: >
  Fetches the spatial-mapping mesh of a HoloLens 2 running hl2ss (or `cellmap replay --mesh`) into
  spatial_mesh.obj, world frame, for cell_mesh.yaml --set mesh=OUT/spatial_mesh.obj.
params:
  host: 127.0.0.1
  port: 3813
nodes:
  - id: surfaces
    type: hl2ss.surfaces
    params: {host: "${host}", port: "${port}"}
  - id: write
    type: io.write_mesh
    inputs: {mesh: surfaces.mesh}
    params: {path: spatial_mesh.obj}
