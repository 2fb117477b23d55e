<?xml version="1.0"?>
<!-- A mesh in a package that no directory above this file is called. -->
<robot name="missing_package">
  <link name="base">
    <visual>
      <geometry>
        <mesh filename="package://no_such_description/meshes/base.stl"/>
      </geometry>
    </visual>
  </link>
</robot>
