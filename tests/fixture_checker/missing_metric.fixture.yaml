# expect: missing_metric.fixture.yaml:5:5: metric 'read.pointz' was not reported (report has: again.bbox_max, again.bbox_min, again.centroid, again.has_normals, again.points, read.file_type, read.format, read.nan_dropped, read.points, summary/stats.bbox_max, summary/stats.bbox_min, summary/stats.centroid, summary/stats.has_normals, summary/stats.points, summary/write.bytes, summary/write.points)
graph: ../graphs/good/read_write.yaml
expect:
  metrics:
    read.pointz: {equals: 307200}
