# The joint alignment on sim's walk of the demo cell (40 frames, seed 1): sim's pose error and a smooth range bias
# field (at most 14 mm) that calibrate_range auto skips. The alignment moves the frames by 4.1 mm and 0.16 deg on
# average (sim's per-frame error: 2 mm and 0.1 deg per axis, 3.5 mm and 0.17 deg in all, plus drift), takes the
# frames' disagreement from 5.31 to 1.94 mm and the map's mean distance to the truth from 7.57 to 5.96 mm (its
# median from 7.25 to 5.49 mm), taking off a leftover field of 7.3 mm at the optical axis with the poses.
# With icp as well (`both`), each aligned frame is then registered against the map fused before it: the same
# alignment, icp moves the frames 13.4 mm on average, and the map is 6.32 mm from the truth (icp pulls each frame
# onto the error of the ones before it, as on the corpus: plugins/robot/README.md).
# Each aligned frame's points lie 1.58 mm (robust spread) about its own surface, which is the frames' noise, so
# they disagree by 1.13 mm beyond it (align_disagreement, which robot.register reads off the scans; a walk with the
# paper's Table I bias: 3.0-5.4 mm).
graph: align_walk.yaml
expect:
  metrics:
    off.range_calibration: {equals: "skipped (the bias is not of the field's form: degree 3 moves the degree-2 field by 47.9 mm RMS over the image, 11.4 sigmas (at most 2 sigmas + 0.5 mm))"}
    fuse.align_unlinked: {equals: 0}
    fuse.align_links: {equals: 240}
    fuse.align_mean_translation: {min: 0.0032, max: 0.0050, measured: 0.00412}
    fuse.align_mean_angle: {min: 0.13, max: 0.20, measured: 0.163}
    fuse.align_residual_before: {near: 0.00531, tol: 0.0002}
    fuse.align_residual_after: {min: 0.0016, max: 0.0024, measured: 0.00194}
    fuse.align_residual_self: {min: 0.0013, max: 0.0019, measured: 0.00158}
    fuse.align_disagreement: {min: 0.00086, max: 0.0014, measured: 0.00113}
    distance_off.mean: {near: 0.00757, tol: 0.0001}
    distance.mean: {min: 0.0056, max: 0.0063, measured: 0.00596}
    both.align_aligned: {equals: 40}
    both.align_residual_after: {near: 0.00194, tol: 0.0001}
    both.icp_unregistered: {equals: 0}
    both.icp_mean_translation: {min: 0.0105, max: 0.0165, measured: 0.01339}
    distance_both.mean: {min: 0.0058, max: 0.0069, measured: 0.00632}
  files:
    # No overlap sees the frames moved as a whole, so the prior holds their mean shift at 0. A rigid turn of the
    # whole walk is unseen too, but it turns every frame alike and shifts each about the walk's centre, and the
    # prior weighs the two together, so the mean turn is not held at 0. Vector metrics are read by index.
    - path: run-report.json
      keys:
        metrics.fuse.align_common_shift.0: {min: -1.0e-5, max: 1.0e-5, measured: -8.4e-9, spread: 6.0e-6}  # the solver's tolerance
        metrics.fuse.align_common_shift.1: {min: -1.0e-5, max: 1.0e-5, measured: 1.8e-7, spread: 6.0e-6}  # the solver's tolerance
        metrics.fuse.align_common_shift.2: {min: -1.0e-5, max: 1.0e-5, measured: -7.0e-9, spread: 6.0e-6}  # the solver's tolerance
        metrics.fuse.align_common_turn_deg.0: {min: -0.055, max: -0.034, measured: -0.0442}
        metrics.fuse.align_common_turn_deg.2: {min: 0.024, max: 0.039, measured: 0.0318}
