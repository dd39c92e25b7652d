graph: recording_good_frames.yaml
expect:
  exit: 0
  metrics:
    read.frames: {equals: 2}
    read.valid_rays: {equals: 48}
    fuse.pixels: {equals: 96}
  files: [cloud.pcd]
