# The 8x6 hl2ss recording as it should be: both frames fuse (every pixel is 1.5-1.6 m away).
graph: hl2ss_fuse.yaml
expect:
  metrics:
    fuse.points: {equals: 96}
  files: [cloud.pcd]
