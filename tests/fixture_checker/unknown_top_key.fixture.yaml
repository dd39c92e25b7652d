# expect: unknown_top_key.fixture.yaml:3:1: error: unknown key 'expects' in the fixture (did you mean 'expect'?) (known: graph, command, set, expect)
graph: ../graphs/good/read_write.yaml
expects:
  exit: 0
