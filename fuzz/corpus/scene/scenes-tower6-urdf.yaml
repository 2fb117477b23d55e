# tower6-urdf: tower6 (three cylinders, two boards and a block) with the paper's robot read from
# assets/robots/paper.urdf instead of written out as links. Format: docs/scene-format.md.
name: tower6-urdf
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
    size: [1.4, 1.0, 0.05]
    position: [0, 0, 0.575]
  - name: build_table
    size: [0.6, 0.6, 0.05]
    position: [1.4, 0, 0.575]
    build_site: true
objects:
  - name: cyl1
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.5, 0.3, 0.7]
    on: table
  - name: cyl2
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.5, 0.1, 0.7]
    on: table
  - name: cyl3
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.5, -0.1, 0.7]
    on: table
  - name: board1
    kind: board
    size: [0.3, 0.6, 0.02]
    position: [-0.15, 0.05, 0.61]
    on: table
  - name: board2
    kind: board
    size: [0.35, 0.4, 0.02]
    position: [0.35, 0.15, 0.61]
    yaw: 0.3                # radians about the vertical axis
    on: table
  - name: block1
    kind: block
    size: [0.08, 0.08, 0.15]
    position: [0.35, 0.15, 0.695]   # board2's top (0.62) + 0.075
    on: board2
robot:                    # the paper's robot read from its URDF (docs/robots.md): 12 hinge and
                          # prismatic coordinates instead of the built-in 15 (quaternions)
  urdf: ../robots/paper.urdf
  base_pose: {position: [0.35, 0, 1.6]}
  end_effector: {link: hand, point: [0, 0, -0.17]}
  joint_limits:
    base_x: {lower: -1.25, upper: 1.55}
    base_y: {lower: -0.7, upper: 0.7}
planner:
  rollouts: 100
  seed: 0
  threads: 1
  seconds: 60
  max_depth: 100
