cellmap: 1
description: >
  cell_live.yaml following a recording instead of a headset (`cellmap live graphs/cell_live_replay.yaml --set
  recording=FOLDER`): a StreamRecorder recording (a capture's recording/, or a simulated cell's) released frame by
  frame at its own timestamps, `pace` times as fast, and fused as it comes; the rest is cell_live.yaml's
  (common/walk_cell.yaml). The walk's last pass writes what cell_raw_depth.yaml writes from the same recording.
params:
  on_doubt: fail           # a doubtful registration fails the run (warn: goes on, the fit flagged in the report and the pose file)
  attached: free           # what touches the arm and nothing else (its leftover points, a tool): free, warn or keep
  recording: ../cellmap-out/demo/cell/recording
  pace: 1                  # 1: the recording's own rate; 2: twice as fast; 0: every frame at once (one pass)
  calibrate_range: auto    # the range bias, fitted on the floor where it fits (floor: fail if not; off: as recorded)
  range_offset: 0          # with calibrate_range off: the headset's bias on the axis, measured once (m)
  range_edge: 0
  range_scale: 0           # the headset's range scale error, measured once (with any calibrate_range: the floor cannot tell it)
  final_refit_frames: 300  # a walk up to this long ends with the batch fusion (the files cellmap run writes); a longer one with its map as fused
  align: joint             # the frames' poses and leftover range bias adjusted together (mapping.depth_fuser; none: as recorded)
  align_frames: 10         # on at most this many frames, refitted on the floor's schedule (0: all, every pass)
  seed_file: cells/demo_seed.yaml      # the seed hologram's pose: where registration starts
  robot: cells/demo_robot.yaml        # sub-graph: robot.model with the URDF and the joint values
  urdf: robots/cellbot/cellbot.urdf
  zones: cells/demo_zones.yaml        # safety zones (zones.read), robot base frame
  edits: cells/demo_edits.yaml        # the user's voxel edits (occupancy.read_edits), robot base frame
outputs:
  map: cell.map
  transform: cell.transform
  occupancy: cell.occupancy
  unpadded: cell.unpadded
  robot: cell.robot
  unseen: cell.unseen
  standpoints: cell.standpoints
nodes:
  - id: recording
    type: mapping.read_stream_recorder
    params: {folder: "${recording}", pace: "${pace}"}
  - id: cell
    include: common/walk_cell.yaml
    inputs: {depth: recording.depth}
    params: {calibrate_range: "${calibrate_range}", range_offset: "${range_offset}", range_edge: "${range_edge}", range_scale: "${range_scale}",
             final_refit_frames: "${final_refit_frames}", align: "${align}", align_frames: "${align_frames}",
             seed_file: "${seed_file}", robot: "${robot}", urdf: "${urdf}", zones: "${zones}", edits: "${edits}",
             on_doubt: "${on_doubt}", attached: "${attached}"}
