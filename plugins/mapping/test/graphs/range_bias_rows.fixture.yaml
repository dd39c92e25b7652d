# A row gradient (0 at the top row, 14 mm at the bottom), 40 frames: calibrate_range auto recovers it as a
# quadratic field within its sigma at the five points. Measured: centre 6.47 ± 0.78 mm (true 7.02), top 3.03 ± 0.90
# (3.52), bottom 9.94 ± 0.71 (10.52), left 6.64 ± 0.82 (7.02), right 6.22 ± 0.83 (7.02); map to truth, mean
# 10.51 mm off, 6.86 mm auto. The bounds are the truth ± 2 sigma.
graph: range_bias_forms.yaml
set: {bias_form: rows}
expect:
  metrics:
    sim.bias_bottom: {near: 0.01052, tol: 0.0001}
    fuse.range_calibration: {equals: applied}
    fuse.range_bias_centre: {min: 0.0055, max: 0.0086}
    fuse.range_bias_top: {min: 0.0017, max: 0.0053}
    fuse.range_bias_bottom: {min: 0.0091, max: 0.0119}
    fuse.range_bias_left: {min: 0.0054, max: 0.0087}
    fuse.range_bias_right: {min: 0.0054, max: 0.0087}
    distance_off.mean: {min: 0.0100}
    distance.mean: {max: 0.0072}
