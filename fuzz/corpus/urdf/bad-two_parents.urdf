<?xml version="1.0"?>
<!-- A link that is the child of two joints. -->
<robot name="two_parents">
  <link name="base"/>
  <link name="arm"/>
  <link name="hand"/>
  <joint name="j1" type="fixed">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="base"/>
    <child link="hand"/>
  </joint>
  <joint name="j3" type="fixed">
    <parent link="arm"/>
    <child link="hand"/>
  </joint>
</robot>
