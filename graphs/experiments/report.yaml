cellmap: 1
description: The demo's report - the three pipelines' figures beside the paper's tables, with pictures.
params:
  runs: ../../cellmap-out/demo     # the folder .ci/demo writes into
nodes:
  - id: report
    type: eval.report
    params:
      runs: {raw depth: "${runs}/raw_depth/run-report.json", spatial mesh: "${runs}/mesh/run-report.json", "spatial mesh, referenced with depth frames": "${runs}/mesh_frames/run-report.json"}
