# The UR5 loads with every mesh (7 collision STLs and ee_link's box) and samples to the expected count.
graph: ur5_model.yaml
expect:
  exit: 0
  metrics:
    model.links: {equals: 11}
    model.movable_joints: {equals: 6}
    model.shapes: {equals: 8}
    model.area: {min: 0.70, max: 0.77, measured: 0.7331}
    model.points: {min: 7000, max: 7700, measured: 7348}