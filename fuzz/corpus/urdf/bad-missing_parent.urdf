<?xml version="1.0"?>
<!-- A joint whose parent link does not exist ('bse' for 'base'). -->
<robot name="missing_parent">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="fixed">
    <parent link="bse"/>
    <child link="arm"/>
  </joint>
</robot>
