# expect: misspelled_files.fixture.yaml:4:3: error: unknown key 'file' in expect (did you mean 'files'?) (known: exit, error, error_contains, stderr_contains, nothing_written, files, metrics)
graph: ../graphs/good/read_write.yaml
expect:
  file: [does_not_exist.pcd]
