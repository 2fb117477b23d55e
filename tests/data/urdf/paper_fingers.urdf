<?xml version="1.0"?>
<!--
  The robot of Toussaint, "Logic-Geometric Programming: An Optimization-Based Approach to Combined
  Task and Motion Planning", IJCAI 2015, as the workbench builds it in scene::paperRobot
  (engine/src/scene/scene.cpp; docs/scene-format.md, "robot"; assets/scenes/tower12.yaml spells
  the same robot out): a gantry carriage moving in x, y and z carrying an arm of three ball joints
  with 0.3, 0.3 and 0.15 m capsule links of radius 0.03 and a 0.08 x 0.08 x 0.02 m gripper box,
  hanging straight down in the neutral posture (q = 0). Every number below is paperRobot's.

  URDF has neither a 3-axis translation joint nor a ball joint, so
  - the carriage's trans3 joint is three prismatic joints base_x, base_y, base_z (in this order)
    through the massless, shapeless links base_x_link and base_y_link;
  - each ball joint J (arm1, arm2, hand) is three continuous revolute joints J_x, J_y, J_z about
    the x, y and z axes, through shapeless links J_x_link and J_y_link: the link's rotation is
    Rx(q_x) Ry(q_y) Rz(q_z), every rotation is reachable; the built-in ball joint is unlimited
    and so are these (continuous). Unlike the quaternion of the built-in ball joint the three
    angles have a singularity (gimbal lock) at q_y = +-pi/2; the neutral posture (all 0) is
    far from it.
  URDF has no capsule either: each capsule is a cylinder plus two spheres of the same radius
  centred at the ends of the cylinder (paperRobot's capsule: radius 0.03, "length" 0.24 between
  the cap centres, so the link spans 0.24 + 2 x 0.03 = 0.3 m).

  The shapes are <collision> elements only (the workbench draws what it collides); there are no
  <inertial> elements: the planner is kinematic. effort="0": no actuator is modelled.

  Collision pairs: the built-in model ignores a link against its parent (they touch at the
  joint: arm1's capsule top touches the carriage box, the capsules of arm1 and arm2 touch at
  the joint). Here the parent of arm1 is the shapeless arm1_y_link, so a reader must skip pairs
  whose links are joined through shapeless links only (base-arm1, arm1-arm2, arm2-hand) to
  keep the built-in behaviour.

  Use: robot: {urdf: ../robots/paper.urdf, base_pose: {position: [0.5, 0, 1.6]},
               end_effector: {link: hand, point: [0, 0, -0.17]}}
  (tower12.yaml's carriage position; docs/robots.md).
-->
<robot name="paper_robot">
  <!-- The carriage's reference frame: a scene places it with robot.base_pose (tower12.yaml:
       position [0.5, 0, 1.6], 1 m above its 0.6 m table tops). The carriage limits below are
       offsets from it. -->
  <link name="gantry"/>

  <!-- The carriage: paperRobot's trans3 joint. paperRobot takes its limits as arguments; these
       are tower12.yaml's (robot.links[0].limits: lower [-1.5, -0.8, -0.8], upper [1.5, 0.8, 0.6],
       metres from the base position), which let it reach over both of tower12's tables. A
       scene overrides them with robot.joint_limits: {base_x: {lower: ..., upper: ...}, ...}.
       velocity: URDF requires one; the built-in carriage has no velocity limit, so this is the
       largest the scene format accepts (1e6 m/s, docs/scene-format.md "robot", limits), i.e.
       unlimited in practice. tower6-rate-limits.yaml's realistic 0.6 m/s and 1.5 m/s^2 go in
       joint_limits: {base_x: {velocity: 0.6, acceleration: 1.5}, ...}. -->
  <joint name="base_x" type="prismatic">
    <parent link="gantry"/>
    <child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" velocity="1000000" effort="0"/>
  </joint>
  <link name="base_x_link"/>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/>
    <child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" velocity="1000000" effort="0"/>
  </joint>
  <link name="base_y_link"/>
  <joint name="base_z" type="prismatic">
    <parent link="base_y_link"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.6" velocity="1000000" effort="0"/>
  </joint>
  <link name="base">
    <!-- paperRobot: the carriage, a 0.2 x 0.2 x 0.1 m box centred at the link origin -->
    <collision><origin xyz="0 0 0"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>

  <!-- Ball joint arm1: paperRobot's origin [0, 0, -0.05] in base,
       the carriage box's bottom face, 0.05 m below its centre; as three continuous joints
       about x, y, z (unlimited, as the built-in ball joint). -->
  <joint name="arm1_x" type="continuous">
    <parent link="base"/>
    <child link="arm1_x_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="arm1_x_link"/>
  <joint name="arm1_y" type="continuous">
    <parent link="arm1_x_link"/>
    <child link="arm1_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="arm1_y_link"/>
  <joint name="arm1_z" type="continuous">
    <parent link="arm1_y_link"/>
    <child link="arm1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="arm1">
    <!-- capsule (paperRobot's capsule(0.03, 0.24, -0.15):
         the 0.3 m link from the joint, z = 0, down to z = -0.3):
         radius 0.03, along z, cap centres [0 0 -0.27] and [0 0 -0.03] -->
    <collision><origin xyz="0 0 -0.15" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.24"/></geometry></collision>
    <collision><origin xyz="0 0 -0.27"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0 0 -0.03"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>

  <!-- Ball joint arm2: paperRobot's origin [0, 0, -0.3] in arm1,
       the end of arm1, 0.3 m below arm1's joint; as three continuous joints
       about x, y, z (unlimited, as the built-in ball joint). -->
  <joint name="arm2_x" type="continuous">
    <parent link="arm1"/>
    <child link="arm2_x_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="arm2_x_link"/>
  <joint name="arm2_y" type="continuous">
    <parent link="arm2_x_link"/>
    <child link="arm2_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="arm2_y_link"/>
  <joint name="arm2_z" type="continuous">
    <parent link="arm2_y_link"/>
    <child link="arm2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="arm2">
    <!-- capsule (paperRobot's capsule(0.03, 0.24, -0.15):
         the 0.3 m link from the joint, z = 0, down to z = -0.3):
         radius 0.03, along z, cap centres [0 0 -0.27] and [0 0 -0.03] -->
    <collision><origin xyz="0 0 -0.15" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.24"/></geometry></collision>
    <collision><origin xyz="0 0 -0.27"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0 0 -0.03"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>

  <!-- Ball joint hand: paperRobot's origin [0, 0, -0.3] in arm2,
       the end of arm2, 0.3 m below arm2's joint; as three continuous joints
       about x, y, z (unlimited, as the built-in ball joint). -->
  <joint name="hand_x" type="continuous">
    <parent link="arm2"/>
    <child link="hand_x_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="hand_x_link"/>
  <joint name="hand_y" type="continuous">
    <parent link="hand_x_link"/>
    <child link="hand_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="hand_y_link"/>
  <joint name="hand_z" type="continuous">
    <parent link="hand_y_link"/>
    <child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="hand">
    <!-- capsule (paperRobot's capsule(0.03, 0.09, -0.075):
         the 0.15 m link from the joint, z = 0, down to z = -0.15):
         radius 0.03, along z, cap centres [0 0 -0.12] and [0 0 -0.03] -->
    <collision><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.09"/></geometry></collision>
    <collision><origin xyz="0 0 -0.12"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0 0 -0.03"/><geometry><sphere radius="0.03"/></geometry></collision>
    <!-- paperRobot: the gripper, a 0.08 x 0.08 x 0.02 m box centred at z = -0.16 (from
         -0.15 to -0.17): its bottom face, [0, 0, -0.17], is the end effector point
         (docs/scene-format.md) -->
    <collision><origin xyz="0 0 -0.16"/><geometry><box size="0.08 0.08 0.02"/></geometry></collision>
  </link>
  <!-- Test fixture (tests/engine/levels/motion_test.cpp, Keyframes.AGrippersFingersMayEnterWhatItTakes):
       paper.urdf with two finger plates fixed under the hand, from 1.5 cm above the
       end-effector point [0, 0, -0.17] to 5 mm below it, 3 cm to either side: 5 mm inside the
       top of what the hand takes, as a URDF hand's closed fingers are (and 15 mm above the table
       under a 2 cm board, beyond the robot's 1 cm margin). -->
  <joint name="fingers_mount" type="fixed">
    <parent link="hand"/>
    <child link="fingers"/>
    <origin xyz="0 0 -0.17" rpy="0 0 0"/>
  </joint>
  <link name="fingers">
    <collision><origin xyz="0 0.03 0.005"/><geometry><box size="0.02 0.01 0.02"/></geometry></collision>
    <collision><origin xyz="0 -0.03 0.005"/><geometry><box size="0.02 0.01 0.02"/></geometry></collision>
  </link>
</robot>
