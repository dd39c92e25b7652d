# The scale error of range_bias_scale (sim's `scale` form, 0.7% of every range) with the headset's scale given,
# as measured once: `range_scale: 0.007` takes it off every range before the floor's fit, which then finds the
# same near-zero field (-0.45 mm at the centre) and the map comes to 6.84 mm from the truth, against 13.64 mm
# uncalibrated and 13.81 mm with the floor's field alone.
graph: range_bias_forms.yaml
set: {bias_form: scale, range_scale: 0.007}
expect:
  metrics:
    fuse.range_scale: {equals: 0.007}
    fuse.range_calibration: {equals: applied}
    fuse.range_bias_centre: {min: -0.0018, max: 0.0009, measured: -0.00045, spread: 0.00077}
    distance_off.mean: {near: 0.01364, tol: 0.0001}
    distance.mean: {min: 0.0060, max: 0.0077, measured: 0.00684}
