# A depth folder whose second frame's header claims 30000 x 30000: refused against the first frame's 8x6 before it
# is decoded (before: 5.5-5.8 s and 1.7 GB, then refused).
graph: folder_fuse.yaml
expect:
  exit: 1
  error_contains: "recordings/folder_huge_png/depth/00001.png (frame 1, timestamp 1): image is 30000x30000, expected 8x6"
  nothing_written: true
