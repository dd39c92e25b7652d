# A scale error of the range, the same at every pixel (sim's `scale` form: 7 mm at 1 m, 14 mm at 2 m, 23 mm at
# 3.3 m), 40 frames: what the floor cannot see. A scaled floor is still a level plane from every frame, so the
# fit finds a field within 1 sigma of zero (-0.46 ± 0.77 mm at the centre), applies it, and the map stays as far
# from the truth as uncalibrated (13.64 mm; 13.81 mm with the near-zero field). What it does to referencing
# (at 0.7% most robots at the wall 5-12 mm off, and accepted; with `range_scale` given, right): plugins/robot/README.md, "A range scale error".
graph: range_bias_forms.yaml
set: {bias_form: scale}
expect:
  metrics:
    sim.bias_centre: {near: 0.007, tol: 0.0001}
    sim.bias_centre_2m: {near: 0.014, tol: 0.0001}
    fuse.range_calibration: {equals: applied}
    fuse.range_bias_centre: {min: -0.0018, max: 0.0009, measured: -0.00046, spread: 0.00077}
    fuse.range_bias_bottom: {min: -0.0019, max: 0.0008, measured: -0.00057, spread: 0.00070}
    distance_off.mean: {near: 0.01364, tol: 0.0001}
    distance.mean: {near: 0.01381, tol: 0.0001}
