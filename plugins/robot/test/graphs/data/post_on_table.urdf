<?xml version="1.0"?>
<!-- The map for the doubtful-fit fixture: the post standing on a 1.2 x 1.2 m table top. -->
<robot name="post_on_table">
  <link name="table">
    <collision><origin xyz="0 0 -0.02"/><geometry><box size="1.2 1.2 0.04"/></geometry></collision>
  </link>
  <link name="post">
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.1" length="0.5"/></geometry></collision>
  </link>
  <joint name="fixed" type="fixed"><parent link="table"/><child link="post"/><origin xyz="0 0 0"/></joint>
</robot>
