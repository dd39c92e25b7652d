# The default folder holds PCL's 397-point bunny; the overriding folder holds a 3-point cloud under the same name.
graph: derived_set.yaml
set:
  data: derived_set_data
expect:
  metrics:
    read.points: {equals: 3}
