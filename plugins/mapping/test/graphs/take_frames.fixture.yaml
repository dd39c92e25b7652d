graph: take_frames.yaml
# The first of two frames: half the pixels of recording_good_frames.fixture.yaml's 96.
expect:
  metrics:
    take.frames_in: {equals: 2}
    take.frames: {equals: 1}
    fuse.frames: {equals: 1}
    fuse.pixels: {equals: 48}
  files: [cloud.pcd]
