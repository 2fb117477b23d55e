<?xml version="1.0"?>
<!-- Every URDF joint type with limits, and box, cylinder and sphere collisions (urdf_test.cpp,
     urdf_scene_test.cpp). The chain base - link1 - link2 - link3 - tool stands straight up at
     q = 0; free_body, slider, wall_slider and follower hang off the base beside it. -->
<robot name="all_joints">
  <material name="grey">
    <color rgba="0.5 0.5 0.5 1"/>
  </material>
  <link name="base">
    <inertial>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.03" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <collision>
      <origin xyz="0 0 0.06"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0.3"/>
      <geometry><box size="0.05 0.05 0.05"/></geometry>
    </collision>
  </link>
  <link name="tool">
    <visual>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="red"><color rgba="1 0 0 0.5"/></material>
    </visual>
  </link>
  <link name="free_body">
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="slider">
    <collision><geometry><box size="0.1 0.1 0.02"/></geometry></collision>
  </link>
  <link name="wall_slider">
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="follower">
    <collision><geometry><box size="0.02 0.02 0.02"/></geometry></collision>
  </link>

  <joint name="j_rev" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="2"/>
    <dynamics damping="0.1"/>
  </joint>
  <joint name="j_cont" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="3"/>
  </joint>
  <joint name="j_pri" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.15"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.2" effort="100" velocity="0.5"/>
  </joint>
  <joint name="j_fixed" type="fixed">
    <parent link="link3"/>
    <child link="tool"/>
    <origin xyz="0 0 0.05" rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="j_float" type="floating">
    <parent link="base"/>
    <child link="free_body"/>
    <origin xyz="0.5 0 0"/>
  </joint>
  <joint name="j_planar" type="planar">
    <parent link="base"/>
    <child link="slider"/>
    <origin xyz="-0.5 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j_planar_x" type="planar">
    <parent link="base"/>
    <child link="wall_slider"/>
    <origin xyz="0 0.5 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="j_mimic" type="revolute">
    <parent link="base"/>
    <child link="follower"/>
    <origin xyz="0 -0.5 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="5" velocity="1"/>
    <mimic joint="j_rev" multiplier="2" offset="0.25"/>
  </joint>
</robot>
