graph: agreement_bad_resolution.yaml
expect:
  exit: 1
  error: "error: node 'agreement' (eval.map_agreement, agreement_bad_resolution.yaml:14:9): eval.map_agreement: map's finest resolution is 0.025 m, reference's 0.05 m: compare maps of the same resolution"
  nothing_written: true
