cellmap: 1
description: An include that names a folder (found by fuzz_graph; it used to end in an unlocated stream error).
nodes:
  - id: sub
    include: data/a_folder
