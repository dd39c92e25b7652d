graph: truncated_png.yaml
expect:
  exit: 1
  error_contains: "00001.png (frame 1, timestamp 1): corrupt PNG: truncated (file ends inside the image data)"
  nothing_written: true
