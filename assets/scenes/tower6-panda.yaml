# tower6-panda: tower6's six pieces (three cylinders, two boards, a block) built by a Franka Panda
# on a mobile base (assets/robots/panda_mobile.urdf, docs/robots.md). The robot stands between
# the table with the pieces (ahead of it) and the build table (to its left); it may drive and
# turn on the floor between them. Format: docs/scene-format.md.
name: tower6-panda
domain: ../domains/tower.pddl
objective:
  type: tower
  support_precision: 10
  spread_weight: 0.3
  centring_weight_single: 1
  centring_weight_several: 0.1
  support_reward: 0.2
  depth_reward: 10
tables:
  - name: table
    size: [0.6, 1.2, 0.05]
    position: [0.85, 0, 0.675]
  - name: build_table
    size: [0.5, 0.5, 0.05]
    position: [0, 0.95, 0.675]
    build_site: true
objects:
  - name: cyl1
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.7, 0.4, 0.8]
    on: table
  - name: cyl2
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.7, 0.2, 0.8]
    on: table
  - name: cyl3
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.7, 0.0, 0.8]
    on: table
  - name: board1
    kind: board
    size: [0.3, 0.4, 0.02]
    position: [0.95, 0.3, 0.71]
    on: table
  - name: board2
    kind: board
    size: [0.3, 0.35, 0.02]
    position: [0.9, -0.3, 0.71]
    yaw: 0.3
    on: table
  - name: block1
    kind: block
    size: [0.08, 0.08, 0.15]
    position: [0.9, -0.3, 0.795]
    on: board2
robot:
  urdf: ../robots/panda_mobile.urdf
  base_pose: {position: [0, 0, 0]}
  end_effector: {link: panda_hand_tcp, point: [0, 0, 0.0095], quat: [0, 1, 0, 0]}
  joint_limits:                  # accelerations: docs/robots.md (URDF has none)
    base_x: {lower: -0.5, upper: 0.5, acceleration: 1.0}
    base_y: {lower: -0.5, upper: 0.5, acceleration: 1.0}
    base_yaw: {acceleration: 1.6}
    torso_lift: {acceleration: 0.5}
    panda_joint1: {acceleration: 15}
    panda_joint2: {acceleration: 7.5}
    panda_joint3: {acceleration: 10}
    panda_joint4: {acceleration: 12.5}
    panda_joint5: {acceleration: 15}
    panda_joint6: {acceleration: 20}
    panda_joint7: {acceleration: 20}
  start: {panda_joint2: -0.7853981633974483, panda_joint4: -2.356194490192345,
          panda_joint6: 1.5707963267948966, panda_joint7: 0.7853981633974483}
  disabled_collisions: [[panda_link5, panda_link7], [panda_link6, panda_hand]]
