graph: redwood_fusion.yaml
set:
  frame_step: 2
expect:
  exit: 0
  metrics:
    fuse.frames_in: {equals: 5}
    fuse.frames: {equals: 3}          # frames 0, 2 and 4
    fuse.pixels: {equals: 921600}     # 3 x 640 x 480
    # 804,363 measured; the three frames' share of the five-frame fusion's 1,340,711 (87% of their pixels)
    fuse.points: {min: 795000, max: 815000, measured: 804363}