# The paper's Table I (the centre 52 mm long at 1 m and 9 mm at 2 m, the bottom 112 mm short at 1 m and 46 mm long
# at 2 m), 40 frames: it varies with range, so no field over the image holds it. It tilts the frames' floors by
# 2 deg and leaves 33 mm after the fit; calibrate_range auto goes on uncalibrated (map mean 16.78 mm from the truth
# either way).
graph: range_bias_forms.yaml
set: {bias_form: table1}
expect:
  metrics:
    sim.bias_bottom: {near: -0.11187, tol: 0.0001}
    sim.bias_bottom_2m: {near: 0.0458, tol: 0.0001}
    fuse.range_calibration: {equals: "skipped (the floor band at -1.625 m is tilted 1.98 deg (median over frames) against up [0, 1, 0]; the fit needs a floor within 1 deg of level (and it leaves 33.1 mm after the fit in image cell row 3 column 4 (of 8), ranges 2.50+ m: a bias of another form than the field's tilts it too))"}
    distance_off.mean: {near: 0.01678, tol: 0.0001}
    distance.mean: {near: 0.01678, tol: 0.0001}
