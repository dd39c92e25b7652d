# Paced at 30 Hz (0.13 s for the 5 frames), a batch run fuses what redwood_fusion.fixture.yaml fuses at once.
graph: redwood_paced.yaml
expect:
  exit: 0
  metrics:
    read.frames: {equals: 5}
    fuse.frames: {equals: 5}
    fuse.pixels: {equals: 1536000}
    fuse.points: {min: 1330000, max: 1350000, measured: 1340711}
