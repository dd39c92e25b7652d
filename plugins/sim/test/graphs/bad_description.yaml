cellmap: 1
description: A cell description with a 2-element size fails with its file, line and column.
nodes:
  - id: sim
    type: sim.cell
    params: {description: bad_cell.yaml, frames: 2}
