<?xml version="1.0"?>
<!--
  A Franka Emika Panda (7 DoF) with a Franka Hand on a mobile base with a vertical lift, for the
  LGP workbench (issue #24). docs/robots.md describes it; every number has its source next to it.

  Sources (the numbers are quoted where used):
  [FCI]   Franka Control Interface documentation, "Robot and interface specifications"
          (frankaemika.github.io/docs/control_parameters.html): the modified (Craig) DH
          parameters, the flange d = 0.107 m, the joint position, velocity, acceleration and
          torque limits of the Panda.
  [FR]    franka_ros, franka_description (github.com/frankaemika/franka_ros): robots/panda/
          joint_limits.yaml (the same limits as [FCI]), robots/common/franka_robot.xacro (the
          hand on panda_link8, the flange, turned by -pi/4 about z), robots/common/
          franka_hand.xacro (the TCP 0.1034 m from the hand frame, the fingers' joints 0.0584 m
          from it, each finger opening 0 to 0.04 m, the fingers' boxes), franka_control/
          config/start_pose.yaml (the "ready" posture), meshes/visual/*.dae (the links'
          surfaces that the capsules below cover).
  [RB]    Clearpath Ridgeback omnidirectional base, github.com/ridgeback/ridgeback:
          ridgeback_description/urdf/ridgeback.urdf.xacro (chassis 0.960 x 0.793 m, deck 0.280 m
          above base_link, wheel radius 0.0759 m, axle 0.05 m above base_link) and
          ridgeback_control/config/control.yaml (x, y: 1.0 m/s, 1.0 m/s^2; yaw: 4.0 rad/s,
          25 rad/s^2).
  [TIAGo] PAL Robotics TIAGo, github.com/pal-robotics/tiago_robot, tiago_description/urdf/
          torso/torso.urdf.xacro: torso_lift_joint 0 to 0.35 m, 0.07 m/s.
  [Fetch] Fetch Robotics, github.com/ZebraDevs/fetch_ros, fetch_description/robots/fetch.urdf:
          torso_lift_joint 0 to 0.38615 m, 0.1 m/s, effort 450 N.

  The arm's kinematics is [FCI]'s DH table converted exactly: joint i's <origin> is
  RotX(alpha_{i-1}) TransX(a_{i-1}) TransZ(d_i), i.e. xyz = (a, -sin(alpha) d, cos(alpha) d),
  rpy = (alpha, 0, 0), axis z (so panda_link1..7 are the DH frames and panda_link8 is the
  flange); this is also franka_description's arm. A throwaway check compared the forward
  kinematics of this file with the DH product at 2000 random configurations (1000 within the
  limits): every frame panda_link1..8 agreed to 2.4e-15 m and 5.6e-16 (rotation entries).

  Collision shapes: capsules only, no meshes. URDF has no capsule: each is a cylinder plus two
  spheres of the same radius centred at the ends of the cylinder. Each Panda link's capsules
  (one to three, along the link frame's x, y or z axis) were fitted to cover every vertex of
  that link's visual mesh in [FR] (meshes/visual/linkN.dae, hand.dae; they also contain every
  vertex of Franka's collision hulls meshes/collision/*.stl) with the least total volume they
  found, then rounded to 0.5 mm with the radii rounded up; they stand 1 to 2 cm off the real
  surface in places (the links are about 0.11 m thick; the radii are 0.042 to 0.089 m). The
  fingers are boxes, the mobile base boxes.
  No <visual> (the workbench draws what it collides) and no <inertial> (the planner is
  kinematic).

  Collision pairs: a link and its parent touch at their joint; a reader skips those pairs (and
  pairs joined through shapeless links only; here no link with shapes has a shapeless parent:
  the hand hangs from panda_link7 directly, the flange panda_link8 is a shapeless leaf). Two
  more pairs should be ignored: panda_link5-panda_link7 and panda_link6-panda_hand (only joints
  6 and 7 lie between them). Their meshes were 2.2 cm and 3.0 cm apart in the postures checked,
  but the capsules, 1 to 2 cm larger than the links, were never more than 9.4 mm and 1.9 mm apart
  in 200 random postures: always inside the planner's 1 cm margin for the robot. MoveIt's panda.srdf (moveit_resources) also disables
  panda_hand-panda_link6 ("Never"). In the start posture below these two pairs are 1.9 mm and
  9.3 mm apart and every other pair at least 2.2 cm (base_link-panda_link0).

  Limits that URDF cannot hold: acceleration. Franka's [FCI] acceleration limits, ready to copy
  into a scene (the scene reader's joint_limits override):

    joint_limits:            # rad/s^2 [FCI]; m/s^2 for the base and the lift
      panda_joint1: {acceleration: 15}
      panda_joint2: {acceleration: 7.5}
      panda_joint3: {acceleration: 10}
      panda_joint4: {acceleration: 12.5}
      panda_joint5: {acceleration: 15}
      panda_joint6: {acceleration: 20}
      panda_joint7: {acceleration: 20}
      base_x: {acceleration: 1.0}      # [RB] control.yaml
      base_y: {acceleration: 1.0}      # [RB] control.yaml
      base_yaw: {acceleration: 1.6}    # derived below (base_yaw)
      torso_lift: {acceleration: 0.5}  # assumed, no published figure found

  Start posture: q4 (panda_joint4) = 0 is outside its limits [-3.0718, -0.0698], so the model's
  q = 0 is not a valid start; use [FR]'s ready posture (start_pose.yaml):
    start: {panda_joint1: 0, panda_joint2: -0.7853981633974483, panda_joint3: 0,
            panda_joint4: -2.356194490192345, panda_joint5: 0, panda_joint6: 1.5707963267948966,
            panda_joint7: 0.7853981633974483}
  (base_x, base_y, base_yaw, torso_lift at 0.)

  End effector: link panda_hand_tcp, point [0, 0, 0.0095] (the bottom of the fingertips, 9.5 mm
  past the TCP: the workbench grasps an object by its top face; the TCP itself is the link's
  origin, [0, 0, 0]).

  Use: robot: {urdf: ../robots/panda_mobile.urdf, base_pose: {position: [x, y, 0]},
               end_effector: {link: panda_hand_tcp, point: [0, 0, 0.0095]}, start: {...},
               joint_limits: {base_x: {lower: ..., upper: ...}, ...}}
-->
<robot name="panda_mobile">
  <!-- The floor under the base's centre: a scene places it with robot.base_pose (z = 0 on
       the floor). -->
  <link name="odom"/>

  <!-- ===================== The mobile base: x, y, yaw, then the lift ===================== -->
  <!-- base_x, base_y: a holonomic (omnidirectional, like [RB]) base as two prismatic joints.
       Limits: +-5 m, a 10 m x 10 m room; the default range; a scene narrows it to its floor with
       robot.joint_limits: {base_x: {lower: ..., upper: ...}}. velocity 1.0 m/s: [RB]
       control.yaml (linear x and y max_velocity 1.0 m/s); acceleration 1.0 m/s^2 ([RB]
       control.yaml max_acceleration) goes in joint_limits. effort="0": no actuator is modelled. -->
  <joint name="base_x" type="prismatic">
    <parent link="odom"/>
    <child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-5" upper="5" velocity="1.0" effort="0"/>
  </joint>
  <link name="base_x_link"/>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/>
    <child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-5" upper="5" velocity="1.0" effort="0"/>
  </joint>
  <link name="base_y_link"/>
  <!-- base_yaw: the heading, unlimited (continuous). velocity 1.6 rad/s (and acceleration
       1.6 rad/s^2 in joint_limits): the rate at which the platform's corners, 0.6226 m from
       its centre (half of 0.960 x 0.793 [RB]), move at the linear limits 1.0 m/s and
       1.0 m/s^2: 1.0 / 0.6226 = 1.606. [RB] control.yaml caps the yaw at 4.0 rad/s and
       25 rad/s^2, far more than a base carrying an arm would use. -->
  <joint name="base_yaw" type="continuous">
    <parent link="base_y_link"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit velocity="1.6" effort="0"/>
  </joint>
  <link name="base_link">
    <!-- The platform: [RB]'s chassis, 0.960 x 0.793 m, from 0.026 m above the floor ([RB]'s
         base_link: axle 0.05 m above it, wheel radius 0.0759 m, so the floor is 0.0259 m below
         it; the wheels under it are not modelled, which keeps a floor more than the planner's
         1 cm margin away) to the deck, 0.280 m higher ([RB] deck_height): top at 0.306 m. -->
    <collision><origin xyz="0 0 0.166"/><geometry><box size="0.96 0.793 0.28"/></geometry></collision>
    <!-- The lift's fixed sleeve on the deck, under the arm's mount 0.25 m ahead of the centre
         (so that the arm reaches past the platform's front edge, 0.23 m ahead of the mount):
         0.24 x 0.24 m, from the deck (0.306 m) to 0.55 m, 5 cm below the mount at the lift's
         lower limit (panda_link0's capsules reach 2.8 cm below the mount). -->
    <collision><origin xyz="0.25 0 0.428"/><geometry><box size="0.24 0.24 0.244"/></geometry></collision>
  </link>

  <!-- torso_lift: a vertical prismatic lift (a torso) under the arm's mount. Range 0 to 0.5 m:
       lifts of this kind travel 0.35 m ([TIAGo]) and 0.386 m ([Fetch]); 0.5 m is chosen so
       that the mount spans 0.60 to 1.10 m above the floor, from which the Panda reaches top
       faces on tables 0.4 to 0.8 m high and towers on them. velocity 0.1 m/s and effort 450 N:
       [Fetch] ([TIAGo]: 0.07 m/s). Acceleration 0.5 m/s^2 (joint_limits): an assumption, no
       published figure found. Origin: the mount point at the lift's lower limit, 0.25 m ahead
       of the base's centre, 0.60 m above the floor. -->
  <joint name="torso_lift" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_link"/>
    <origin xyz="0.25 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" velocity="0.1" effort="450"/>
  </joint>
  <link name="torso_link">
    <!-- The moving column, 0.2 x 0.2 x 0.55 m under the mount (its top face): at the lower
         limit its bottom is inside the platform (0.05 m above the floor), at the upper limit
         at the sleeve's top (0.55 m). It touches only its parent base_link and its child
         panda_link0. -->
    <collision><origin xyz="0 0 -0.275"/><geometry><box size="0.2 0.2 0.55"/></geometry></collision>
  </link>

  <!-- ============================ The Panda arm ([FCI], [FR]) ============================ -->
  <!-- panda_link0, the arm's base, sits on the column's top face, its x axis forward (the
       base's x). -->
  <joint name="panda_mount" type="fixed">
    <parent link="torso_link"/>
    <child link="panda_link0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="panda_link0">
    <!-- capsule (left half of the base):
         radius 0.089, along x, cap centres [-0.1 0.032 0.061] and [0.028 0.032 0.061] -->
    <collision><origin xyz="-0.036 0.032 0.061" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.089" length="0.128"/></geometry></collision>
    <collision><origin xyz="-0.1 0.032 0.061"/><geometry><sphere radius="0.089"/></geometry></collision>
    <collision><origin xyz="0.028 0.032 0.061"/><geometry><sphere radius="0.089"/></geometry></collision>
    <!-- capsule (right half of the base):
         radius 0.089, along x, cap centres [-0.1 -0.032 0.061] and [0.028 -0.032 0.061] -->
    <collision><origin xyz="-0.036 -0.032 0.061" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.089" length="0.128"/></geometry></collision>
    <collision><origin xyz="-0.1 -0.032 0.061"/><geometry><sphere radius="0.089"/></geometry></collision>
    <collision><origin xyz="0.028 -0.032 0.061"/><geometry><sphere radius="0.089"/></geometry></collision>
  </link>

  <!-- [FCI] DH row 1: a = 0, d = 0.333, alpha = 0
       -> origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
       Limits [FCI] (= [FR] joint_limits.yaml): q1 in [-2.8973, 2.8973] rad, 2.1750 rad/s, 87 N m;
       acceleration 15 rad/s^2 in joint_limits (URDF has none). -->
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
  </joint>
  <link name="panda_link1">
    <!-- capsule (around joint 1, the lower part):
         radius 0.071, along z, cap centres [0 0 -0.155] and [0 0 -0.089] -->
    <collision><origin xyz="0 0 -0.122" rpy="0 0 0"/><geometry><cylinder radius="0.071" length="0.066"/></geometry></collision>
    <collision><origin xyz="0 0 -0.155"/><geometry><sphere radius="0.071"/></geometry></collision>
    <collision><origin xyz="0 0 -0.089"/><geometry><sphere radius="0.071"/></geometry></collision>
    <!-- capsule (joint 2 housing):
         radius 0.076, along y, cap centres [0 -0.063 -0.013] and [0 -0.033 -0.013] -->
    <collision><origin xyz="0 -0.048 -0.013" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.076" length="0.03"/></geometry></collision>
    <collision><origin xyz="0 -0.063 -0.013"/><geometry><sphere radius="0.076"/></geometry></collision>
    <collision><origin xyz="0 -0.033 -0.013"/><geometry><sphere radius="0.076"/></geometry></collision>
  </link>

  <!-- [FCI] DH row 2: a = 0, d = 0, alpha = -pi/2
       -> origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
       Limits [FCI] (= [FR] joint_limits.yaml): q2 in [-1.7628, 1.7628] rad, 2.1750 rad/s, 87 N m;
       acceleration 7.5 rad/s^2 in joint_limits (URDF has none). -->
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.1750" effort="87"/>
  </joint>
  <link name="panda_link2">
    <!-- capsule (joint 2 housing):
         radius 0.066, along z, cap centres [0 -0.008 0.0665] and [0 -0.008 0.0765] -->
    <collision><origin xyz="0 -0.008 0.0715" rpy="0 0 0"/><geometry><cylinder radius="0.066" length="0.01"/></geometry></collision>
    <collision><origin xyz="0 -0.008 0.0665"/><geometry><sphere radius="0.066"/></geometry></collision>
    <collision><origin xyz="0 -0.008 0.0765"/><geometry><sphere radius="0.066"/></geometry></collision>
    <!-- capsule (the upper arm up to joint 3):
         radius 0.069, along y, cap centres [0 -0.179 0.0115] and [0 -0.012 0.0115] -->
    <collision><origin xyz="0 -0.0955 0.0115" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.069" length="0.167"/></geometry></collision>
    <collision><origin xyz="0 -0.179 0.0115"/><geometry><sphere radius="0.069"/></geometry></collision>
    <collision><origin xyz="0 -0.012 0.0115"/><geometry><sphere radius="0.069"/></geometry></collision>
  </link>

  <!-- [FCI] DH row 3: a = 0, d = 0.316, alpha = pi/2
       -> origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
       Limits [FCI] (= [FR] joint_limits.yaml): q3 in [-2.8973, 2.8973] rad, 2.1750 rad/s, 87 N m;
       acceleration 10 rad/s^2 in joint_limits (URDF has none). -->
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
  </joint>
  <link name="panda_link3">
    <!-- capsule (around joint 3):
         radius 0.067, along z, cap centres [0 0 -0.0905] and [0 0 -0.0655] -->
    <collision><origin xyz="0 0 -0.078" rpy="0 0 0"/><geometry><cylinder radius="0.067" length="0.025"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0905"/><geometry><sphere radius="0.067"/></geometry></collision>
    <collision><origin xyz="0 0 -0.0655"/><geometry><sphere radius="0.067"/></geometry></collision>
    <!-- capsule (joint 4 housing (elbow)):
         radius 0.067, along y, cap centres [0.079 0.0185 -0.008] and [0.079 0.0555 -0.008] -->
    <collision><origin xyz="0.079 0.037 -0.008" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.067" length="0.037"/></geometry></collision>
    <collision><origin xyz="0.079 0.0185 -0.008"/><geometry><sphere radius="0.067"/></geometry></collision>
    <collision><origin xyz="0.079 0.0555 -0.008"/><geometry><sphere radius="0.067"/></geometry></collision>
  </link>

  <!-- [FCI] DH row 4: a = 0.0825, d = 0, alpha = pi/2
       -> origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
       Limits [FCI] (= [FR] joint_limits.yaml): q4 in [-3.0718, -0.0698] rad, 2.1750 rad/s, 87 N m;
       acceleration 12.5 rad/s^2 in joint_limits (URDF has none). -->
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.1750" effort="87"/>
  </joint>
  <link name="panda_link4">
    <!-- capsule (joint 4 housing (elbow)):
         radius 0.066, along z, cap centres [-0.004 0.0085 0.01] and [-0.004 0.0085 0.058] -->
    <collision><origin xyz="-0.004 0.0085 0.034" rpy="0 0 0"/><geometry><cylinder radius="0.066" length="0.048"/></geometry></collision>
    <collision><origin xyz="-0.004 0.0085 0.01"/><geometry><sphere radius="0.066"/></geometry></collision>
    <collision><origin xyz="-0.004 0.0085 0.058"/><geometry><sphere radius="0.066"/></geometry></collision>
    <!-- capsule (the start of the forearm):
         radius 0.063, along y, cap centres [-0.0825 0.019 0] and [-0.0825 0.098 0] -->
    <collision><origin xyz="-0.0825 0.0585 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.063" length="0.079"/></geometry></collision>
    <collision><origin xyz="-0.0825 0.019 0"/><geometry><sphere radius="0.063"/></geometry></collision>
    <collision><origin xyz="-0.0825 0.098 0"/><geometry><sphere radius="0.063"/></geometry></collision>
  </link>

  <!-- [FCI] DH row 5: a = -0.0825, d = 0.384, alpha = -pi/2
       -> origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
       Limits [FCI] (= [FR] joint_limits.yaml): q5 in [-2.8973, 2.8973] rad, 2.6100 rad/s, 12 N m;
       acceleration 15 rad/s^2 in joint_limits (URDF has none). -->
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
  </joint>
  <link name="panda_link5">
    <!-- capsule (the forearm near the elbow):
         radius 0.068, along z, cap centres [-0.002 0.006 -0.2305] and [-0.002 0.006 -0.1675] -->
    <collision><origin xyz="-0.002 0.006 -0.199" rpy="0 0 0"/><geometry><cylinder radius="0.068" length="0.063"/></geometry></collision>
    <collision><origin xyz="-0.002 0.006 -0.2305"/><geometry><sphere radius="0.068"/></geometry></collision>
    <collision><origin xyz="-0.002 0.006 -0.1675"/><geometry><sphere radius="0.068"/></geometry></collision>
    <!-- capsule (the forearm's slim part):
         radius 0.042, along z, cap centres [0.002 0.082 -0.1865] and [0.002 0.082 -0.0455] -->
    <collision><origin xyz="0.002 0.082 -0.116" rpy="0 0 0"/><geometry><cylinder radius="0.042" length="0.141"/></geometry></collision>
    <collision><origin xyz="0.002 0.082 -0.1865"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision><origin xyz="0.002 0.082 -0.0455"/><geometry><sphere radius="0.042"/></geometry></collision>
    <!-- capsule (joint 6 housing (wrist)):
         radius 0.065, along y, cap centres [-0.001 0.0565 -0.002] and [-0.001 0.0865 -0.002] -->
    <collision><origin xyz="-0.001 0.0715 -0.002" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.065" length="0.03"/></geometry></collision>
    <collision><origin xyz="-0.001 0.0565 -0.002"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision><origin xyz="-0.001 0.0865 -0.002"/><geometry><sphere radius="0.065"/></geometry></collision>
  </link>

  <!-- [FCI] DH row 6: a = 0, d = 0, alpha = pi/2
       -> origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
       Limits [FCI] (= [FR] joint_limits.yaml): q6 in [-0.0175, 3.7525] rad, 2.6100 rad/s, 12 N m;
       acceleration 20 rad/s^2 in joint_limits (URDF has none). -->
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.6100" effort="12"/>
  </joint>
  <link name="panda_link6">
    <!-- capsule (around joint 6):
         radius 0.064, along z, cap centres [0.005 0.004 0.005] and [0.005 0.004 0.015] -->
    <collision><origin xyz="0.005 0.004 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.064" length="0.01"/></geometry></collision>
    <collision><origin xyz="0.005 0.004 0.005"/><geometry><sphere radius="0.064"/></geometry></collision>
    <collision><origin xyz="0.005 0.004 0.015"/><geometry><sphere radius="0.064"/></geometry></collision>
    <!-- capsule (joint 7 housing):
         radius 0.063, along y, cap centres [0.081 -0.015 0.002] and [0.081 0.028 0.002] -->
    <collision><origin xyz="0.081 0.0065 0.002" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.063" length="0.043"/></geometry></collision>
    <collision><origin xyz="0.081 -0.015 0.002"/><geometry><sphere radius="0.063"/></geometry></collision>
    <collision><origin xyz="0.081 0.028 0.002"/><geometry><sphere radius="0.063"/></geometry></collision>
  </link>

  <!-- [FCI] DH row 7: a = 0.088, d = 0, alpha = pi/2
       -> origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
       Limits [FCI] (= [FR] joint_limits.yaml): q7 in [-2.8973, 2.8973] rad, 2.6100 rad/s, 12 N m;
       acceleration 20 rad/s^2 in joint_limits (URDF has none). -->
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
  </joint>
  <link name="panda_link7">
    <!-- capsule (the flange):
         radius 0.055, along z, cap centres [0 0 0.0727] and [0 0 0.0827] -->
    <collision><origin xyz="0 0 0.0777" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.01"/></geometry></collision>
    <collision><origin xyz="0 0 0.0727"/><geometry><sphere radius="0.055"/></geometry></collision>
    <collision><origin xyz="0 0 0.0827"/><geometry><sphere radius="0.055"/></geometry></collision>
    <!-- capsule (the flange's bulge at 45 degrees):
         radius 0.042, along z, cap centres [0.042 0.042 0.0748] and [0.042 0.042 0.0848] -->
    <collision><origin xyz="0.042 0.042 0.0798" rpy="0 0 0"/><geometry><cylinder radius="0.042" length="0.01"/></geometry></collision>
    <collision><origin xyz="0.042 0.042 0.0748"/><geometry><sphere radius="0.042"/></geometry></collision>
    <collision><origin xyz="0.042 0.042 0.0848"/><geometry><sphere radius="0.042"/></geometry></collision>
  </link>

  <!-- [FCI] flange: d = 0.107 m along panda_link7's z. panda_link8 is the flange frame, a
       shapeless leaf. -->
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>

  <!-- ============================ The Franka Hand ([FR]) ============================ -->
  <!-- On the flange, turned by -pi/4 about z ([FR] franka_robot.xacro: the hand on
       panda_link8 with rpy 0 0 -pi/4). It hangs from panda_link7 with the flange's offset folded in (the same pose)
       so that the hand's collision shapes have panda_link7, which they touch, as their parent. -->
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0.107" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand">
    <!-- capsule (the hand body, across the fingers' direction y):
         radius 0.049, along y, cap centres [0 -0.079 0.0217] and [0 0.079 0.0217] -->
    <collision><origin xyz="0 0 0.0217" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.049" length="0.158"/></geometry></collision>
    <collision><origin xyz="0 -0.079 0.0217"/><geometry><sphere radius="0.049"/></geometry></collision>
    <collision><origin xyz="0 0.079 0.0217"/><geometry><sphere radius="0.049"/></geometry></collision>
  </link>

  <!-- panda_hand_tcp: [FR]'s TCP, 0.1034 m past the flange along its z (the hand frame is on
       the flange), the point between the fingertips: the natural end effector.
       The fingers are fixed here (the planner has no gripper coordinate) and carried by this
       link, so that they belong to the end-effector link, which the planner lets touch the
       object it holds. Their opening: each finger 0.025 m from the centre ([FR]'s finger joint
       value, range 0 to 0.04), 5 cm between the fingertip pads, the grip on an object 4 to 6 cm
       wide; change the two boxes' y (+-0.038 = opening + 0.013) for another. Each finger is one box
       around [FR]'s finger collision boxes and its finger mesh (meshes/visual/finger.dae): x
       +-0.011, y -0.0005 to 0.0265 from the pad's plane, z 0 to 0.0545 from the finger joint,
       which is 0.0584 m from the hand frame: the fingertips end
       0.0584 + 0.0545 - 0.1034 = 0.0095 m past the TCP, the end effector point
       [0, 0, 0.0095] (docs/robots.md). -->
  <joint name="panda_hand_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="panda_hand_tcp">
    <!-- the left finger (+y), then the right finger (-y) -->
    <collision><origin xyz="0 0.038 -0.01775"/><geometry><box size="0.022 0.027 0.0545"/></geometry></collision>
    <collision><origin xyz="0 -0.038 -0.01775"/><geometry><box size="0.022 0.027 0.0545"/></geometry></collision>
  </link>
</robot>
