# Issue #14 item 4: a board resting on a cylinder passes through a tall block standing on the
# table beside it. Each rests correctly on its own supporter (the same-supporter check passes);
# the board and the block interpenetrate by 70 mm (the board must move 70 mm along x to clear).
name: interpenetrating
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
    position: [0, 0, 0.7]
    on: table
  - name: board1
    kind: board
    size: [0.3, 0.1, 0.02]
    position: [0.04, 0, 0.81]
    on: cyl1
  - name: block1
    kind: block
    size: [0.06, 0.06, 0.3]
    position: [0.15, 0, 0.75]
    on: table
robot:
  links:
    - name: base
      parent: world
      joint: trans3
      position: [0.5, 0, 1.6]
      limits:
        lower: [-1, -1, -0.8]
        upper: [1, 1, 0.6]
      shapes:
        - type: box
          size: [0.2, 0.2, 0.1]
    - name: arm
      parent: base
      joint: hinge
      axis: [0, 1, 0]
      position: [0, 0, -0.05]
      shapes:
        - type: sphere
          radius: 0.05
        - type: mesh
          mesh: ../meshes/tetra.obj
          position: [0, 0, -0.2]
planner:
  rollouts: 10
  seed: 3
