# scale.bin 1 (metres per unit) where hl2ss writes 1000: every range is 1500 m, past the 3.3 m cut-off (before:
# exit 0, an empty cloud and a warning).
graph: hl2ss_fuse.yaml
set: {recording: recordings/hl2ss_scale_one}
expect:
  exit: 1
  error_contains: "recordings/hl2ss_scale_one/frames/1000.png (frame 0, timestamp 1000): 0 of 96 pixels within 1-3.3 m (the measured ranges' median is 1524 m at 1 m per depth unit): nothing to map; is "
  stderr_contains: ["recordings/hl2ss_scale_one/calibration/scale.bin in millimetres (1000 depth units per metre)?"]
  nothing_written: true
