graph: raw_depth_sim.yaml
# Table III/IV's other corner: per-frame ICP on, no MLS and planes.
set:
  icp: true
  clean: ../../../graphs/common/clean_basic.yaml
expect:
  metrics:
    referencing.translation_mm: {min: 8.248, max: 12.37, measured: 10.31}
    distance.mean: {min: 0.006008, max: 0.009012, measured: 0.00751}
    distance.p75: {min: 0.007832, max: 0.0122, measured: 0.00979}
  files: [workspace.bt, zones.scene]
