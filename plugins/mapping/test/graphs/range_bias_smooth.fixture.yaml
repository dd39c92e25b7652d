# A smooth random field over the image (four waves of 1.4-3 image widths, at most 14 mm), 40 frames: not of the
# field's form. The floor alone would take it (1 mm left after the fit), but the cubic moves the quadratic field by
# 47.9 mm RMS, 11.4 sigmas, so calibrate_range auto goes on uncalibrated and the map is the uncalibrated one
# (mean 7.57 mm from the truth). Over seeds 1-7 it skipped 7 of 7 (the closest at 2.3 and 2.5 sigmas; seed 2,
# at 2.5, applied with the old bound of 3 sigmas, had taken the map from 8.1 to 10.4 mm).
graph: range_bias_forms.yaml
set: {bias_form: smooth}
expect:
  metrics:
    sim.bias_max: {near: 0.014, tol: 0.0001}
    fuse.range_calibration: {equals: "skipped (the bias is not of the field's form: degree 3 moves the degree-2 field by 47.9 mm RMS over the image, 11.4 sigmas (at most 2 sigmas + 0.5 mm))"}
    fuse.range_bias_centre: {equals: 0.0}
    distance_off.mean: {near: 0.00757, tol: 0.0001}
    distance.mean: {near: 0.00757, tol: 0.0001}
  stderr_contains:
    - "warning mapping.depth_fuser: calibrate_range auto: going on uncalibrated: the bias is not of the field's form: "
