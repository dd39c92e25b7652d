# An 8-bit PGM (maxval 255) among the long-throw frames is some other picture, not depth: refused, not fused.
graph: recording_eight_bit.yaml
expect:
  exit: 1
  error_contains: "eight_bit/Depth Long Throw/1001.pgm (frame 1, timestamp 1001): an 8-bit image (maxval 255), not a 16-bit depth frame (maxval 65535)"
  nothing_written: true
