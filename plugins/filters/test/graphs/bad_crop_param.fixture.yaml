graph: bad_crop_param.yaml
expect:
  exit: 2
  error_contains: "bad_crop_param.yaml:10:26: error: parameter 'radius' of node 'crop' (filter.crop) was set but is never read with these settings"
  nothing_written: true
