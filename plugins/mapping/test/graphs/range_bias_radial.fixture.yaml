# sim's radial bias (5 mm on the axis, 30 mm more at the widest ray), 40 frames: calibrate_range auto recovers it
# as a quadratic field (the cubic's weakest component, 2.5 mm RMS, is over the 2 mm the walk must tell) within
# its sigma at the five points, and halves the map's distance to the truth. Measured: centre 4.70 ± 0.86 mm (true
# 5.20), top 9.30 ± 0.96 (9.51), bottom 5.90 ± 0.79 (6.55), left 8.59 ± 0.88 (8.94), right 7.72 ± 0.94 (8.44);
# map to truth, mean 11.99 mm off, 6.87 mm auto. The bounds are the truth ± 2 sigma.
graph: range_bias_forms.yaml
set: {bias_form: radial}
expect:
  metrics:
    sim.bias_centre: {near: 0.00520, tol: 0.0001}
    fuse.range_calibration: {equals: applied}
    fuse.range_degree: {equals: 2}
    fuse.range_bias_centre: {min: 0.0035, max: 0.0069}
    fuse.range_bias_top: {min: 0.0076, max: 0.0114}
    fuse.range_bias_bottom: {min: 0.0050, max: 0.0081}
    fuse.range_bias_left: {min: 0.0072, max: 0.0107}
    fuse.range_bias_right: {min: 0.0066, max: 0.0103}
    fuse.range_bias_centre_sigma: {max: 0.0015}
    distance_off.mean: {min: 0.0115}
    distance.mean: {max: 0.0072}
