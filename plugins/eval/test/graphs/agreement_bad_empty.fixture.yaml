graph: agreement_bad_empty.yaml
expect:
  exit: 1
  error: "error: node 'agreement' (eval.map_agreement, agreement_bad_empty.yaml:18:9): eval.map_agreement: input 'map' holds no occupied voxel: no share of it can agree or disagree"
  nothing_written: true
