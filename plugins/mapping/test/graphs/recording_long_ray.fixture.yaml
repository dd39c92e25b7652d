# A ray of length 2 would put every point of its pixel at twice its range: refused, naming the pixel.
graph: recording_long_ray.yaml
expect:
  exit: 1
  error_contains: "long_ray/Depth Long Throw_lut.bin: pixel (5, 1): ray (0, 0, 2) is not a unit vector (length 2)"
  nothing_written: true
