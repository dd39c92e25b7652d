# A mesh without a face has nothing to sample or register against.
graph: empty_obj.yaml
expect:
  exit: 1
  error_contains: "data/empty.obj: no vertices and no faces: not a mesh"
  nothing_written: true
