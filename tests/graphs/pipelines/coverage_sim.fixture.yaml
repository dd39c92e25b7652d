graph: coverage_sim.yaml
# occupancy.coverage against the ground truth on the demo walk (90 frames) and the same walk cut short. The
# measure needs no truth; truth_seen says what share of the true surface within reach the map holds. Every figure
# is deterministic (the same with --jobs 1 and 2); bounds are 25% about it.
expect:
  metrics:
    quarter/take.frames: {equals: 22}
    half/take.frames: {equals: 45}
    full/take.frames: {equals: 90}
    # A quarter of the walk: 19.5% of the reachable surface unseen by the measure, 15.9% by the truth.
    quarter/coverage/coverage.unseen_share: {min: 0.1484, max: 0.242, measured: 0.1952}
    quarter/truth_seen.reference_overlap_fraction: {min: 0.6391, max: 1, measured: 0.8409}
    quarter/coverage/coverage.standpoints: {equals: 3}
    # Half: 5.9% by the measure (it errs on the side of unseen), 0.45% by the truth.
    half/coverage/coverage.unseen_share: {min: 0.04475, max: 0.07301, measured: 0.05888}
    half/truth_seen.reference_overlap_fraction: {min: 0.7566, max: 1, measured: 0.9955}
    # The whole walk: 1.8% unseen, under the 5% that says the cell is done; the truth 0.38%.
    full/coverage/coverage.unseen_share: {min: 0.01335, max: 0.02177, measured: 0.01756}
    full/coverage/coverage.unseen_cells: {min: 15, max: 23, measured: 19}
    full/coverage/coverage.reachable_cells: {min: 823, max: 1341, measured: 1082}
    full/truth_seen.reference_overlap_fraction: {min: 0.7571, max: 1, measured: 0.9962}
