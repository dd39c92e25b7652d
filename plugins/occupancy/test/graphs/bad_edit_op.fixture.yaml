graph: bad_edit_op.yaml
expect:
  exit: 1
  error_contains: "bad_edits.yaml:3:10: edit 2: unknown op 'grow' (expected add, remove, move, fill_box or clear_box)"
  nothing_written: true
