<?xml version="1.0"?>
<!-- A link name the scene cannot use (a space). -->
<robot name="bad_name">
  <link name="base"/>
  <link name="upper arm"/>
  <joint name="j1" type="fixed">
    <parent link="base"/>
    <child link="upper arm"/>
  </joint>
</robot>
