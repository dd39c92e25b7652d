# A row gradient (0 at the top row, 14 mm at the bottom), 40 frames: calibrate_range auto recovers it as a
# quadratic field within 1 sigma at the five points, and takes the map's mean distance to the truth from 10.51 to
# 6.86 mm. Recovered against true: centre 6.47 ± 0.78 mm (7.02), top 3.03 ± 0.90 (3.52), bottom 9.94 ± 0.71
# (10.52), left 6.64 ± 0.82 (7.02), right 6.22 ± 0.83 (7.02). The bounds are 2 sigma (spread: the sigma) and hold
# the truth.
graph: range_bias_forms.yaml
set: {bias_form: rows}
expect:
  metrics:
    sim.bias_bottom: {near: 0.01052, tol: 0.0001}
    fuse.range_calibration: {equals: applied}
    fuse.range_bias_centre: {min: 0.0050, max: 0.0080, measured: 0.00647, spread: 0.00078}
    fuse.range_bias_top: {min: 0.0013, max: 0.0048, measured: 0.00303, spread: 0.00090}
    fuse.range_bias_bottom: {min: 0.0086, max: 0.0113, measured: 0.00994, spread: 0.00071}
    fuse.range_bias_left: {min: 0.0051, max: 0.0082, measured: 0.00664, spread: 0.00082}
    fuse.range_bias_right: {min: 0.0046, max: 0.0078, measured: 0.00622, spread: 0.00083}
    distance_off.mean: {near: 0.01051, tol: 0.0001}
    distance.mean: {near: 0.00686, tol: 0.0001}
