<?xml version="1.0"?>
<!-- A revolute joint without <limit> (urdfdom requires one). -->
<robot name="no_limit">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
