<?xml version="1.0"?>
<!-- A loop: arm and hand are each other's parents, not connected to the root 'base'. -->
<robot name="loop">
  <link name="base"/>
  <link name="arm"/>
  <link name="hand"/>
  <joint name="j1" type="fixed">
    <parent link="arm"/>
    <child link="hand"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="hand"/>
    <child link="arm"/>
  </joint>
</robot>
