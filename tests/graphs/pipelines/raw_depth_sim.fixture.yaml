graph: raw_depth_sim.yaml
expect:
  metrics:
    sim.frames: {equals: 30}
    referencing.translation_mm: {max: 25}
    referencing.rotation_deg: {max: 2.5}
    distance.mean: {max: 0.02}
    distance.p75: {max: 0.025}
    voxels.cuboid.truth: {min: 100, max: 200}
    voxels.fn_reachable: {max: 40}
    workspace/edit.add_voxels: {equals: 1}
    workspace/edit.fill_box_voxels: {min: 1}
    workspace/contact.cleared: {min: 1}
    workspace/pad.added_1: {min: 1000}
  files: [workspace.bt, workspace.ot, zones.scene, zones.yaml, zones_controller.yaml, workspace_cloud.pcd]
