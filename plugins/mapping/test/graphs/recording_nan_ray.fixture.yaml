# A NaN in the ray table is a corrupt calibration, not a hole: refused, naming the pixel.
graph: recording_nan_ray.yaml
expect:
  exit: 1
  error_contains: "nan_ray/Depth Long Throw_lut.bin: pixel (3, 2): ray (nan, 0, 1) is not finite"
  nothing_written: true
