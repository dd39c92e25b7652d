# Each corpus robot loads through robot.model with every mesh, both geometries. The figures are the URDF's own
# (links, movable joints, geometry elements) and the meshes' triangles and area as tests/data/robots/corpus_figures.py
# computes them without cellmap (its own STL, OBJ and glTF readers, COLLADA through Debian's `assimp export`). The
# UR3e's glTF is y-up and robot.model turns it z-up: a turn leaves these figures as they are, and
# Model.DrakesGltfMeshesStandZUp checks it against the URDF's own primitives.
graph: corpus_models.yaml
expect:
  exit: 0
  metrics:
    kr5_collision.links: {equals: 8}
    kr5_collision.movable_joints: {equals: 6}
    kr5_collision.shapes: {equals: 7}
    kr5_collision.triangles: {equals: 8730}
    kr5_collision.area: {near: 1.040087, tol: 1.0e-5}
    kr5_visual.links: {equals: 8}
    kr5_visual.movable_joints: {equals: 6}
    kr5_visual.shapes: {equals: 7}
    kr5_visual.triangles: {equals: 8730}
    kr5_visual.area: {near: 1.040087, tol: 1.0e-5}
    iiwa_collision.links: {equals: 8}
    iiwa_collision.movable_joints: {equals: 7}
    iiwa_collision.shapes: {equals: 8}
    iiwa_collision.triangles: {equals: 14758}
    iiwa_collision.area: {near: 1.022924, tol: 1.0e-5}
    iiwa_visual.links: {equals: 8}
    iiwa_visual.movable_joints: {equals: 7}
    iiwa_visual.shapes: {equals: 8}
    iiwa_visual.triangles: {equals: 14758}
    iiwa_visual.area: {near: 1.022925, tol: 1.0e-5}
    lwr_collision.links: {equals: 8}
    lwr_collision.movable_joints: {equals: 7}
    lwr_collision.shapes: {equals: 8}
    lwr_collision.triangles: {equals: 668}
    lwr_collision.area: {near: 1.018930, tol: 1.0e-5}
    lwr_visual.links: {equals: 8}
    lwr_visual.movable_joints: {equals: 7}
    lwr_visual.shapes: {equals: 8}
    lwr_visual.triangles: {equals: 8942}
    lwr_visual.area: {near: 0.550906, tol: 1.0e-5}
    xarm6_collision.links: {equals: 8}
    xarm6_collision.movable_joints: {equals: 6}
    xarm6_collision.shapes: {equals: 7}
    xarm6_collision.triangles: {equals: 2396}
    xarm6_collision.area: {near: 0.648403, tol: 1.0e-5}
    xarm6_visual.links: {equals: 8}
    xarm6_visual.movable_joints: {equals: 6}
    xarm6_visual.shapes: {equals: 7}
    xarm6_visual.triangles: {equals: 33767}
    xarm6_visual.area: {near: 0.789448, tol: 1.0e-5}
    irb2400_collision.links: {equals: 9}
    irb2400_collision.movable_joints: {equals: 6}
    irb2400_collision.shapes: {equals: 7}
    irb2400_collision.triangles: {equals: 1918}
    irb2400_collision.area: {near: 4.142239, tol: 1.0e-5}
    irb2400_visual.links: {equals: 9}
    irb2400_visual.movable_joints: {equals: 6}
    irb2400_visual.shapes: {equals: 7}
    irb2400_visual.triangles: {equals: 12640}
    irb2400_visual.area: {near: 4.278957, tol: 1.0e-5}
    kr16_collision.links: {equals: 9}
    kr16_collision.movable_joints: {equals: 6}
    kr16_collision.shapes: {equals: 7}
    kr16_collision.triangles: {equals: 3332}
    kr16_collision.area: {near: 3.596521, tol: 1.0e-5}
    kr16_visual.links: {equals: 9}
    kr16_visual.movable_joints: {equals: 6}
    kr16_visual.shapes: {equals: 7}
    kr16_visual.triangles: {equals: 17748}
    kr16_visual.area: {near: 4.281285, tol: 1.0e-5}
    mh5_collision.links: {equals: 7}
    mh5_collision.movable_joints: {equals: 6}
    mh5_collision.shapes: {equals: 7}
    mh5_collision.triangles: {equals: 10210}
    mh5_collision.area: {near: 0.968188, tol: 1.0e-5}
    mh5_visual.links: {equals: 7}
    mh5_visual.movable_joints: {equals: 6}
    mh5_visual.shapes: {equals: 7}
    mh5_visual.triangles: {equals: 18486}
    mh5_visual.area: {near: 0.972069, tol: 1.0e-5}
    lrmate_collision.links: {equals: 10}
    lrmate_collision.movable_joints: {equals: 6}
    lrmate_collision.shapes: {equals: 7}
    lrmate_collision.triangles: {equals: 8136}
    lrmate_collision.area: {near: 0.964005, tol: 1.0e-5}
    lrmate_visual.links: {equals: 10}
    lrmate_visual.movable_joints: {equals: 6}
    lrmate_visual.shapes: {equals: 7}
    lrmate_visual.triangles: {equals: 8136}
    lrmate_visual.area: {near: 0.964005, tol: 1.0e-5}
    jaco_collision.links: {equals: 13}
    jaco_collision.movable_joints: {equals: 6}
    jaco_collision.shapes: {equals: 11}
    jaco_collision.triangles: {equals: 27056}
    jaco_collision.area: {near: 0.371626, tol: 1.0e-5}
    jaco_visual.links: {equals: 13}
    jaco_visual.movable_joints: {equals: 6}
    jaco_visual.shapes: {equals: 17}
    jaco_visual.triangles: {equals: 27728}
    jaco_visual.area: {near: 0.437222, tol: 1.0e-5}
    ur3e_collision.links: {equals: 10}
    ur3e_collision.movable_joints: {equals: 6}
    ur3e_collision.shapes: {equals: 13}
    ur3e_collision.triangles: {equals: 0}
    ur3e_collision.area: {near: 0.531426, tol: 1.0e-5}
    ur3e_visual.links: {equals: 10}
    ur3e_visual.movable_joints: {equals: 6}
    ur3e_visual.shapes: {equals: 7}
    ur3e_visual.triangles: {equals: 29818}
    ur3e_visual.area: {near: 0.441800, tol: 1.0e-5}
