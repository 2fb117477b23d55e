# Bad scene (test fixture, valid.yaml with one change): a velocity limit of 0 for a trans3 joint
name: fixture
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
  - name: board1
    kind: board
    size: [0.3, 0.4, 0.02]
    position: [0.1, 0, 0.61]
    on: table
  - name: block1
    kind: block
    size: [0.06, 0.06, 0.1]
    position: [0.1, 0, 0.67]
    on: board1
robot:
  links:
    - name: base
      parent: world
      joint: trans3
      position: [0.5, 0, 1.6]
      limits:
        lower: [-1, -1, -0.8]
        upper: [1, 1, 1]
        velocity: [1, 0, 1]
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
