<?xml version="1.0"?>
<!-- A box size that is not three numbers. -->
<robot name="bad_number">
  <link name="base">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry>
        <box size="0.1 0.1 wide"/>
      </geometry>
    </collision>
  </link>
</robot>
