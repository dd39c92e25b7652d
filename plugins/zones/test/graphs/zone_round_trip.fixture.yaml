graph: zone_round_trip.yaml
expect:
  metrics:
    read.zones: {equals: 6}
    reread.zones: {equals: 6}
    write.zones: {equals: 6}
    moveit.objects: {equals: 3}   # fence, pillar, floor
    moveit.zones: {equals: 6}
  files: [zones_out.yaml, cell.scene, cell_zones.yaml]
