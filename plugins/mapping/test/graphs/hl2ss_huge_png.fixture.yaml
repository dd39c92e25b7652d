# Frame 1001's header claims 30000 x 30000 over 142 bytes: refused by its header against the 8x6 calibration,
# before a pixel is allocated (before: 5.5-5.8 s and 1.7 GB, then refused).
graph: hl2ss_fuse.yaml
set: {recording: recordings/hl2ss_huge_png}
expect:
  exit: 1
  error_contains: "recordings/hl2ss_huge_png/frames/1001.png (frame 1, timestamp 1001): image is 30000x30000, expected 8x6"
  nothing_written: true
