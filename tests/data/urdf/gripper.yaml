# The gripper of gripper_description/urdf/gripper.urdf (meshes, package://, a mimic finger, a root
# link named world) over two tables (urdf_scene_test.cpp).
name: urdf_gripper
domain: ../domains/tower.pddl
tables:
  - name: table
    size: [1.0, 0.8, 0.05]
    position: [0, 0, 0.575]
  - name: site
    size: [0.5, 0.5, 0.05]
    position: [1.0, 0, 0.575]
    build_site: true
robot:
  urdf: gripper_description/urdf/gripper.urdf
  base_pose:
    position: [0.5, 0, 0]
  start:
    finger_joint: 0.02
