# sim's radial bias (5 mm on the axis, 30 mm more at the widest ray), 40 frames: calibrate_range auto recovers it
# as a quadratic field (the cubic's weakest component, 2.5 mm RMS, is over the 2 mm the walk must tell) within
# 1 sigma at the five points, and nearly halves the map's distance to the truth (mean 11.99 mm off, 6.87 mm auto).
# Recovered against true: centre 4.70 ± 0.86 mm (5.20), top 9.30 ± 0.96 (9.51), bottom 5.90 ± 0.79 (6.55), left
# 8.59 ± 0.88 (8.94), right 7.72 ± 0.94 (8.44). The bounds are 2 sigma (spread: the sigma) and hold the truth.
graph: range_bias_forms.yaml
set: {bias_form: radial}
expect:
  metrics:
    sim.bias_centre: {near: 0.00520, tol: 0.0001}
    fuse.range_calibration: {equals: applied}
    fuse.range_degree: {equals: 2}
    fuse.range_bias_centre: {min: 0.0030, max: 0.0064, measured: 0.00470, spread: 0.00086}
    fuse.range_bias_top: {min: 0.0074, max: 0.0112, measured: 0.00930, spread: 0.00096}
    fuse.range_bias_bottom: {min: 0.0044, max: 0.0074, measured: 0.00590, spread: 0.00079}
    fuse.range_bias_left: {min: 0.0069, max: 0.0103, measured: 0.00859, spread: 0.00088}
    fuse.range_bias_right: {min: 0.0059, max: 0.0095, measured: 0.00772, spread: 0.00094}
    fuse.range_bias_centre_sigma: {min: 0.00065, max: 0.00107, measured: 0.00086}
    distance_off.mean: {near: 0.01199, tol: 0.0001}
    distance.mean: {near: 0.00687, tol: 0.0001}
