# tower6 with the carriage's velocity and acceleration limited: level 3's path keeps 0.6 m/s and
# 1.5 m/s^2 on each axis (the workbench's Joints tab plots them against the limits). Otherwise
# tower6 (three cylinders, two boards and a block). Format: docs/scene-format.md.
name: tower6-rate-limits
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
robot:                    # the paper's robot: trans3 base + 3 ball joints, 15 coordinates
  links:
    - name: base            # a gantry carriage 1 m above the table tops
      parent: world
      joint: trans3
      position: [0.35, 0, 1.6]
      limits:               # offsets from 'position', metres
        lower: [-1.25, -0.7, -0.8]
        upper: [1.55, 0.7, 0.6]
        velocity: [0.6, 0.6, 0.6]       # m/s of the carriage (docs/komo.md, "Rate limits")
        acceleration: [1.5, 1.5, 1.5]   # m/s^2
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
