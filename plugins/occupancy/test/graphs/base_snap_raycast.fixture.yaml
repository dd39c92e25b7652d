# A ray-cast map carves from the sensor to each point: the snap of marked points does not apply to it.
graph: base_snap.yaml
set: {base_snap: 0.004, mode: raycast}
expect:
  exit: 2
  error: "base_snap.yaml:16:54: error: node 'build' (occupancy.build): parameter 'base_snap' is read only with mode mark"
