<?xml version="1.0"?>
<!-- A revolute joint whose lower limit is above its upper limit. -->
<robot name="lower_above_upper">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j2" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="1.2" upper="0.5" effort="10" velocity="1"/>
  </joint>
</robot>
