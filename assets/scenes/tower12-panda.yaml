# tower12-panda: tower12's twelve pieces (four cylinders, four boards, three blocks and the cup)
# for the Franka Panda on its mobile base (assets/robots/panda_mobile.urdf, docs/robots.md): the
# objective is the cup's height on the build table to the robot's left; the pieces lie on the
# table ahead of it, within the arm's reach once the base has moved. Format: docs/scene-format.md.
name: tower12-panda
domain: ../domains/tower.pddl
objective:
  type: cup_height
  cup: cup
  support_precision: 10
  spread_weight: 0.3
  centring_weight_single: 1
  centring_weight_several: 0.1
  support_reward: 0.2
  height_reward: 50         # per metre of the cup's height
tables:
  - name: table
    size: [0.7, 1.4, 0.05]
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
    position: [0.62, 0.55, 0.8]
    on: table
  - name: cyl2
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.62, 0.4, 0.8]
    on: table
  - name: cyl3
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.62, -0.4, 0.8]
    on: table
  - name: cyl4
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.62, -0.55, 0.8]
    on: table
  - name: board1
    kind: board
    size: [0.3, 0.4, 0.02]
    position: [0.97, 0.42, 0.71]
    on: table
  - name: board2
    kind: board
    size: [0.25, 0.35, 0.02]
    position: [0.97, -0.05, 0.71]
    on: table
  - name: board3
    kind: board
    size: [0.3, 0.25, 0.02]
    position: [0.97, -0.45, 0.71]
    on: table
  - name: board4
    kind: board
    size: [0.2, 0.4, 0.02]
    position: [0.68, 0, 0.71]
    on: table
  - name: block1
    kind: block
    size: [0.08, 0.08, 0.15]
    position: [0.66, 0.27, 0.775]
    on: table
  - name: block2
    kind: block
    size: [0.06, 0.1, 0.12]
    position: [0.66, -0.27, 0.76]
    yaw: -0.4
    on: table
  - name: block3
    kind: block
    size: [0.1, 0.07, 0.18]
    position: [0.97, -0.05, 0.81]   # board2's top (0.72) + 0.09
    on: board2
  - name: cup
    kind: cup
    radius: 0.04
    height: 0.1
    mesh: ../meshes/cup.obj
    position: [0.97, -0.45, 0.77]   # board3's top (0.72) + 0.05
    on: board3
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
