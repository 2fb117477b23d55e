<?xml version="1.0"?>
<!-- A gripper with meshes (urdf_test.cpp): its root link is `world` (the scene's world), meshes by
     package://, by a relative path and scaled, and a mimic finger, as a Panda hand has. -->
<robot name="gripper">
  <material name="blue">
    <color rgba="0 0 1 1"/>
  </material>
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="palm"/>
    <origin xyz="0 0 1.2"/>
  </joint>
  <link name="palm">
    <visual>
      <geometry><mesh filename="package://gripper_description/meshes/palm.stl"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <geometry><mesh filename="../meshes/palm.stl" scale="2 1 0.5"/></geometry>
    </collision>
  </link>
  <joint name="finger_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger"/>
    <origin xyz="0 0 -0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="finger">
    <collision>
      <origin xyz="0 0 -0.02"/>
      <geometry><mesh filename="package://gripper_description/meshes/finger.obj"/></geometry>
    </collision>
  </link>
  <joint name="finger_joint2" type="prismatic">
    <parent link="palm"/>
    <child link="finger2"/>
    <origin xyz="0 -0.03 -0.1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="finger_joint" multiplier="1" offset="0.005"/>
  </joint>
  <link name="finger2">
    <collision>
      <origin xyz="0 0 -0.02"/>
      <geometry><mesh filename="package://gripper_description/meshes/finger.obj"/></geometry>
    </collision>
  </link>
</robot>
