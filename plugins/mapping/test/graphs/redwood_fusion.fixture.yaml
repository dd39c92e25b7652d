graph: redwood_fusion.yaml
expect:
  exit: 0
  metrics:
    read.frames: {equals: 5}
    read.valid_rays: {equals: 307200}
    fuse.frames: {equals: 5}
    fuse.pixels: {equals: 1536000}
    # 1,340,711 measured: 87% of the 5 x 640 x 480 pixels lie in 0.3-5 m
    fuse.points: {min: 1330000, max: 1350000, measured: 1340711}