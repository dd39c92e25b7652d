cellmap: 1
description: The box zones of a zone file, read by the example plugin's zones-file reader.
nodes:
  - id: boxes
    type: example.zone_boxes
    params: {path: zones.yaml}
