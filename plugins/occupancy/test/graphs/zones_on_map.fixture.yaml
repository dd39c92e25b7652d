graph: zones_on_map.yaml
expect:
  metrics:
    zones.zones: {equals: 4}
    contact.zones: {equals: 1}
    contact.cleared: {equals: 8}
    contact.occupied: {equals: 24}
    moveit.objects: {equals: 2}       # the keep-out prism and half-space
  files: [cell.bt, cell.scene, cell_zones.yaml, zones_out.yaml]
