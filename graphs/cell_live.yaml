cellmap: 1
description: >
  Live raw-depth mapping (`cellmap live graphs/cell_live.yaml --hl2ss HOST`): a HoloLens 2's long-throw stream
  over hl2ss, recorded into the output's recording/ as it comes and fused frame by frame (1 m to 3.3 m); the rest
  (common/walk_cell.yaml) is cell_raw_depth.yaml, run on a schedule while the person walks and once more when the
  walk ends, with coverage (common/coverage.yaml: what of the reach the walk has not seen yet, and where to stand),
  which the page shows while the person walks. The recording maps offline with cell_raw_depth.yaml to the same
  workspace (cell_raw_depth_coverage.yaml: with the coverage too); cell_live_replay.yaml follows it again live.
params:
  on_doubt: fail           # a doubtful registration fails the run (warn: goes on, the fit flagged in the report and the pose file)
  attached: free           # what touches the arm and nothing else (its leftover points, a tool): free, warn or keep
  host: 127.0.0.1        # the headset (cellmap live --hl2ss HOST[:PORT] sets host and port)
  port: 3805
  reconnect_for: 10      # the walk ends after this long without a frame (s): a Wi-Fi drop shorter than it is ridden out
  stride: 1
  icp: false
  align: joint             # the frames' poses and leftover range bias adjusted together (mapping.depth_fuser; none: as recorded)
  align_frames: 10         # on at most this many frames, refitted on the floor's schedule (0: all, every pass)
  calibrate_range: auto    # the range bias, fitted on the floor where it fits (floor: fail if not; off: as recorded)
  range_offset: 0          # with calibrate_range off: the headset's bias on the axis, measured once (m)
  range_edge: 0
  range_scale: 0           # the headset's range scale error, measured once (with any calibrate_range: the floor cannot tell it)
  map_voxel: 0.01          # the fuser keeps one point per voxel, their mean: the walk's memory grows with the surface seen
  scan_voxel: 0.05         # and one ray per voxel of this edge and frame, for coverage
  scan_view_cell: 0.2      # and a frame's rays only when no earlier frame stood in this cell looking the same way: bounded memory
  final_refit_frames: 300  # a walk up to this long ends with the batch fusion (the files cellmap run writes); a longer one with its map as fused
  seed_file: cells/demo_seed.yaml      # the seed hologram's pose: where registration starts
  robot: cells/demo_robot.yaml        # sub-graph: robot.model with the URDF and the joint values
  urdf: robots/cellbot/cellbot.urdf
  zones: cells/demo_zones.yaml        # safety zones (zones.read), robot base frame
  edits: cells/demo_edits.yaml        # the user's voxel edits (occupancy.read_edits), robot base frame
  clean: common/clean.yaml    # common/clean_basic.yaml: without MLS and planes
  workspace: common/workspace.yaml   # common/workspace_raycast.yaml: free space ray-cast (cell_raw_depth_raycast.yaml)
outputs:
  map: cell.map
  transform: cell.transform
  occupancy: cell.occupancy
  unpadded: cell.unpadded
  robot: cell.robot
  unseen: cell.unseen
  standpoints: cell.standpoints
nodes:
  - id: stream
    type: hl2ss.stream
    params: {host: "${host}", port: "${port}", recording: recording, reconnect_for: "${reconnect_for}"}
  - id: cell
    include: common/walk_cell.yaml
    inputs: {depth: stream.depth}
    params: {stride: "${stride}", icp: "${icp}", align: "${align}", align_frames: "${align_frames}", calibrate_range: "${calibrate_range}", range_offset: "${range_offset}",
             range_edge: "${range_edge}", range_scale: "${range_scale}", map_voxel: "${map_voxel}", scan_voxel: "${scan_voxel}",
             scan_view_cell: "${scan_view_cell}",
             final_refit_frames: "${final_refit_frames}",
             seed_file: "${seed_file}", robot: "${robot}", urdf: "${urdf}", zones: "${zones}", edits: "${edits}",
             clean: "${clean}", workspace: "${workspace}", on_doubt: "${on_doubt}", attached: "${attached}"}
