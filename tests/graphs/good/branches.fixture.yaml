graph: branches.yaml
expect:
  metrics:
    bunny.points: {equals: 397}
    bunny_stats.points: {equals: 397}
    milk.points: {min: 1000}
  files: [bunny.ply]
