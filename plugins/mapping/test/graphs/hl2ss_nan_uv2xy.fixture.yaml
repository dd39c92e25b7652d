# Every uv2xy entry NaN: a ray table without a ray maps nothing (before: exit 0, an empty cloud and a warning).
graph: hl2ss_fuse.yaml
set: {recording: recordings/hl2ss_nan_uv2xy}
expect:
  exit: 1
  error_contains: "recordings/hl2ss_nan_uv2xy/calibration/uv2xy.bin: no pixel has a ray (all 48 entries of the 8x6 table are NaN or infinite): not a calibration of this camera"
  nothing_written: true
