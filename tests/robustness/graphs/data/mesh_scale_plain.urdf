<?xml version="1.0"?>
<robot name="r">
  <link name="world"/>
  <link name="base">
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="arm">
    <collision>
      <geometry><mesh filename="../../../data/robots/example-robot-data/robots/panda_description/meshes/collision/link1.stl" scale="1 1 1"/></geometry>
    </collision>
  </link>
  <link name="flange"/>
  <joint name="fix" type="fixed"><parent link="world"/><child link="base"/></joint>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="tool" type="fixed"><parent link="arm"/><child link="flange"/></joint>
</robot>
