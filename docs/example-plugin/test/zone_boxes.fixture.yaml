graph: zone_boxes.yaml
expect:
  metrics:
    boxes.boxes: {equals: 1}
    boxes.volume: {near: 0.32, tol: 1e-9}   # 0.8 x 0.5 x 0.8
