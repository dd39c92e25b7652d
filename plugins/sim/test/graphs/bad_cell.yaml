name: bad
floor: {size: [5, 5]}
objects:
  - name: cuboid
    type: box
    size: [0.2, 0.2]
    position: [0, 0, 0]
