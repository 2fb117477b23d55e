<?xml version="1.0"?>
<!-- A misspelled joint type. -->
<robot name="unknown_type">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="revolut">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
