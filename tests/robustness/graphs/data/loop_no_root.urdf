<?xml version="1.0"?>
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j2" type="fixed">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="j3" type="fixed">
    <parent link="b"/>
    <child link="a"/>
  </joint>
</robot>
