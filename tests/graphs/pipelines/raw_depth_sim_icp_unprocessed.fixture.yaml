graph: raw_depth_sim.yaml
# Table III/IV's other corner: per-frame ICP on, no MLS and planes.
set:
  icp: true
  clean: ../../../graphs/common/clean_basic.yaml
expect:
  metrics:
    referencing.translation_mm: {max: 25}
    distance.mean: {max: 0.02}
    distance.p75: {max: 0.025}
  files: [workspace.bt, zones.scene]
