graph: take_frames.yaml
set:
  count: 3
expect:
  exit: 1
  error_contains: "mapping.take_frames: count 3 is more than the sequence's 2 frames"
  nothing_written: true
