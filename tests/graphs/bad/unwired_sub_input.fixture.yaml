graph: unwired_sub_input.yaml
expect:
  exit: 2
  error: "unwired_sub_input.yaml:6:9: error: sub-graph 'summary' (../common/summarise.yaml) needs its input 'cloud' wired: its node 'summary/stats' (io.cloud_stats) takes it as required input 'cloud' (cloud)"
