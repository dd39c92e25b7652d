# The same with calibrate_range floor, the strict mode: the run fails with the reason and what to do.
graph: range_bias_forms.yaml
set: {bias_form: table1, calibrate_range: floor}
expect:
  exit: 1
  error_contains: "calibrate_range floor: the floor band at -1.625 m is tilted 1.98 deg (median over frames) against up [0, 1, 0]; the fit needs a floor within 1 deg of level (and it leaves 33.1 mm after the fit in image cell row 3 column 4 (of 8), ranges 2.50+ m: a bias of another form than the field's tilts it too); is `up` the world's up? or set calibrate_range: off and give range_offset and range_edge"
  nothing_written: true
