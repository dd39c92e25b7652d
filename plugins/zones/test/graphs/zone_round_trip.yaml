cellmap: 1
description: >
  Zones read, written and read again (the second read parses what the first write would produce, committed
  as zones_written.yaml), exported as a MoveIt scene and controller YAML.
nodes:
  - id: read
    type: zones.read
    params: {path: zones.yaml}
  - id: reread
    type: zones.read
    params: {path: zones_written.yaml}
  - id: write
    type: zones.write
    params: {path: zones_out.yaml}
    inputs: {zones: read.zones}
  - id: moveit
    type: zones.export_moveit
    params: {scene: cell.scene, controller: cell_zones.yaml, scene_name: cell}
    inputs: {zones: reread.zones}
