# The first frame's header claims 100000 x 100000 over 142 bytes (it sizes the folder's ray table): refused by the
# bytes it holds (before: decode_png zero-filled 20 GB and the run died out of memory without naming the file).
graph: folder_fuse.yaml
set: {recording: recordings/folder_huge_first}
expect:
  exit: 1
  error_contains: "recordings/folder_huge_first/depth/00000.png: PNG header says 100000x100000 (20000000000 bytes of pixels), more than its 142 bytes can hold (deflate expands at most 1032:1): a damaged or forged header"
  nothing_written: true
