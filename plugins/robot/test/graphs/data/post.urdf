<?xml version="1.0"?>
<!-- A "robot" that is a plain cylinder: turned about its axis it looks the same, so no map can tell its yaw. -->
<robot name="post">
  <link name="base_link">
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.1" length="0.5"/></geometry></collision>
  </link>
</robot>
