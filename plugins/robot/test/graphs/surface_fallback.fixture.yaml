# The default surface (visual) falls back to a link's collision geometry when its visual mesh does not load, and
# says so, rather than failing a URDF that loaded before the surface was sampled from the visual meshes. The area
# is the collision cylinder's (2 pi 0.1 0.5 + 2 pi 0.1^2 = 0.37699 m2) plus the visual box's (0.24 m2).
graph: surface_fallback.yaml
expect:
  exit: 0
  stderr_contains: ["robot.model: the surface samples the collision geometry of link 'base_link'", "mesh 'meshes/not_shipped.stl' not found"]
  metrics:
    model.surface_fallbacks: {equals: 1}
    model.shapes: {equals: 2}
    model.area: {near: 0.61699, tol: 1.0e-4}
