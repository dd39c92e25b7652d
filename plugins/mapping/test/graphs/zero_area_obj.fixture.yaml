# An OBJ whose every triangle has zero area: refused naming the file (before: the sampler's refusal named the
# node, "sample: input 'mesh': every triangle is degenerate").
graph: zero_area_obj.yaml
expect:
  exit: 1
  error: "error: node 'read' (io.read_mesh, zero_area_obj.yaml:4:9): zero_area.obj: every one of its 3 triangles has zero area (all corners on a line): no surface to map"
  nothing_written: true
