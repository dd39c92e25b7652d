<?xml version="1.0"?>
<!-- A slender arm for the registration trials: a small base, a long thin upper arm and a longer, thinner
     forearm (1.5 cm radius over 0.55 m), the case where a few mm of mesh error is a large share of a link. -->
<robot name="slender_arm">
  <link name="base_link">
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.06" length="0.08"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.04" length="0.08"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <collision><origin xyz="0 0 0.225"/><geometry><cylinder radius="0.025" length="0.45"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <collision><origin xyz="0 0 0.275"/><geometry><cylinder radius="0.015" length="0.55"/></geometry></collision>
  </link>
  <link name="tool_link">
    <collision><origin xyz="0 0 0.03"/><geometry><box size="0.04 0.04 0.06"/></geometry></collision>
  </link>
  <joint name="pan" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.08"/><axis xyz="0 0 1"/><limit lower="-3.14" upper="3.14" effort="10" velocity="1"/>
  </joint>
  <joint name="lift" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.08"/><axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 0 0.45"/><axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="10" velocity="1"/>
  </joint>
  <joint name="wrist" type="fixed">
    <parent link="forearm_link"/><child link="tool_link"/>
    <origin xyz="0 0 0.55"/>
  </joint>
</robot>
