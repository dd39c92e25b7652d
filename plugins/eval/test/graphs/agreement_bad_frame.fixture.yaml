graph: agreement_bad_frame.yaml
expect:
  exit: 1
  error: "error: node 'agreement' (eval.map_agreement, agreement_bad_frame.yaml:10:9): eval.map_agreement: map is in frame 'panda_link0', reference in 'base_link': compare maps of the same frame"
  nothing_written: true
