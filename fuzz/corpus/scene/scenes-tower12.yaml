# tower12: four cylinders, four boards, three blocks and a cup (drawn and collided as
# ../meshes/cup.obj); the objective is the introduction's: lift the cup as high as possible,
# stably placed. The cup starts on a board. Format: docs/scene-format.md.
name: tower12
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
    size: [1.6, 1.2, 0.05]
    position: [0, 0, 0.575]
  - name: build_table
    size: [0.6, 0.6, 0.05]
    position: [1.5, 0, 0.575]
    build_site: true
objects:
  - name: cyl1
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.65, 0.45, 0.7]
    on: table
  - name: cyl2
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.65, 0.25, 0.7]
    on: table
  - name: cyl3
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.65, 0.05, 0.7]
    on: table
  - name: cyl4
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.65, -0.15, 0.7]
    on: table
  - name: board1
    kind: board
    size: [0.3, 0.6, 0.02]
    position: [-0.4, 0.2, 0.61]
    on: table
  - name: board2
    kind: board
    size: [0.25, 0.4, 0.02]
    position: [-0.05, 0.3, 0.61]
    on: table
  - name: board3
    kind: board
    size: [0.4, 0.3, 0.02]
    position: [0.45, 0.35, 0.61]
    on: table
  - name: board4
    kind: board
    size: [0.2, 0.5, 0.02]
    position: [-0.1, -0.3, 0.61]
    on: table
  - name: block1
    kind: block
    size: [0.08, 0.08, 0.15]
    position: [0.2, -0.2, 0.675]
    on: table
  - name: block2
    kind: block
    size: [0.06, 0.1, 0.12]
    position: [0.35, -0.2, 0.66]
    yaw: -0.4
    on: table
  - name: block3
    kind: block
    size: [0.1, 0.07, 0.18]
    position: [0.5, -0.2, 0.69]
    on: table
  - name: cup
    kind: cup
    radius: 0.04
    height: 0.1
    mesh: ../meshes/cup.obj
    position: [0.45, 0.35, 0.67]    # board3's top (0.62) + 0.05
    on: board3
robot:                    # the paper's robot: trans3 base + 3 ball joints, 15 coordinates
  links:
    - name: base            # a gantry carriage 1 m above the table tops
      parent: world
      joint: trans3
      position: [0.5, 0, 1.6]
      limits:               # offsets from 'position', metres
        lower: [-1.5, -0.8, -0.8]
        upper: [1.5, 0.8, 0.6]
      shapes:
        - type: box
          size: [0.2, 0.2, 0.1]
    - name: arm1            # the arm hangs straight down in its neutral posture
      parent: base
      joint: ball
      position: [0, 0, -0.05]
      shapes:
        - type: capsule
          radius: 0.03
          length: 0.24
          position: [0, 0, -0.15]
    - name: arm2
      parent: arm1
      joint: ball
      position: [0, 0, -0.3]
      shapes:
        - type: capsule
          radius: 0.03
          length: 0.24
          position: [0, 0, -0.15]
    - name: hand
      parent: arm2
      joint: ball
      position: [0, 0, -0.3]
      shapes:
        - type: capsule
          radius: 0.03
          length: 0.09
          position: [0, 0, -0.075]
        - type: box         # the gripper
          size: [0.08, 0.08, 0.02]
          position: [0, 0, -0.16]
planner:
  rollouts: 100
  seed: 0
  threads: 1
  seconds: 60
  max_depth: 100
