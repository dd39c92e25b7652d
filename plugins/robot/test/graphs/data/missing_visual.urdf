<?xml version="1.0"?>
<!-- A description shipped without one of its visual meshes: base_link's visual file is not there, its collision
     cylinder is. link_1's visual box (0.2 m) is smaller than its collision box (0.3 m). -->
<robot name="missing_visual">
  <link name="base_link">
    <visual><geometry><mesh filename="meshes/not_shipped.stl"/></geometry></visual>
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.1" length="0.5"/></geometry></collision>
  </link>
  <link name="link_1">
    <visual><geometry><box size="0.2 0.2 0.2"/></geometry></visual>
    <collision><geometry><box size="0.3 0.3 0.3"/></geometry></collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/><child link="link_1"/><origin xyz="0 0 0.65"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
