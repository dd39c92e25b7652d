graph: branches.yaml
expect:
  metrics:
    bunny.points: {equals: 397}
    bunny_stats.points: {equals: 397}
    milk.points: {equals: 13704}
  files: [bunny.ply]
