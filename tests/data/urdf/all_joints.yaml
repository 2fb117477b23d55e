# A robot from a URDF file (all_joints.urdf: every joint type) over two tables (urdf_scene_test.cpp).
name: urdf_all_joints
domain: ../domains/tower.pddl
objective:
  type: tower
tables:
  - name: table
    size: [1.0, 0.8, 0.05]
    position: [0, 0, 0.575]
  - name: site
    size: [0.5, 0.5, 0.05]
    position: [1.0, 0, 0.575]
    build_site: true
objects:
  - name: cyl1
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.3, 0.2, 0.7]
    on: table
robot:
  urdf: all_joints.urdf
  base_pose:
    position: [0.5, 0, 1.5]
    yaw: 0.25
  end_effector:
    link: tool
    point: [0, 0, 0.02]
  joint_limits:
    j_rev:
      acceleration: 4
    j_pri:
      upper: 0.15
      velocity: 0.4
    j_cont:
      lower: -3
      upper: 3
  start:
    j_rev: 0.3
    j_pri: 0.05
    j_float: [0, 0, 0.1, 1, 0, 0, 0]
planner:
  rollouts: 10
  seed: 3
