<?xml version="1.0"?>
<robot name="r">
  <link name="base"/>
  <link name="a"/>
  <joint name="j1" type="fixed">
    <parent link="base"/>
    <child link="a"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="a"/>
    <child link="ghost"/>
  </joint>
</robot>
