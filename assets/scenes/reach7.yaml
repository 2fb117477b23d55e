# reach7: the successor library's (rai) KOMO reaching test in this format, for `lgp bench reach`
# (docs/komo.md, docs/benchmarks.md): a chain of seven hinge joints on a 1 m stem, each link a
# capsule of length 0.4 and radius 0.1, the joints 0.2 m apart and turned by 45 degrees about z
# against each other; the end effector 0.3 m beyond the last joint. The benchmark moves the end
# effector onto the target point (1, -0.5, 1) around the obstacle sphere. No objects: the scene
# is for motion only (the floor is its build site). Format: docs/scene-format.md.
name: reach7
domain: ../domains/tower.pddl
tables:
  - name: floor
    size: [3, 3, 0.05]
    position: [0, 0, -0.025]
    build_site: true
objects: []
obstacles:
  - name: obstacle
    type: sphere
    radius: 0.5
    position: [1, -1.5, 0.8]
robot:
  links:
    - name: stem
      parent: world
      joint: fixed
      shapes:
        - type: capsule
          radius: 0.1
          length: 0.8
          position: [0, 0, 0.5]
    - name: link1
      parent: stem
      joint: hinge
      axis: [1, 0, 0]
      position: [0, 0, 1]
      limits:
        lower: [-2.5]
        upper: [2.5]
      shapes:
        - type: capsule
          radius: 0.1
          length: 0.4
          position: [0, 0, 0.2]
    - name: link2
      parent: link1
      joint: hinge
      axis: [1, 0, 0]
      position: [0, 0, 0.2]
      yaw: 0.7853981633974483
      limits:
        lower: [-2.5]
        upper: [2.5]
      shapes:
        - type: capsule
          radius: 0.1
          length: 0.4
          position: [0, 0, 0.2]
    - name: link3
      parent: link2
      joint: hinge
      axis: [1, 0, 0]
      position: [0, 0, 0.2]
      yaw: 0.7853981633974483
      limits:
        lower: [-2.5]
        upper: [2.5]
      shapes:
        - type: capsule
          radius: 0.1
          length: 0.4
          position: [0, 0, 0.2]
    - name: link4
      parent: link3
      joint: hinge
      axis: [1, 0, 0]
      position: [0, 0, 0.2]
      yaw: 0.7853981633974483
      limits:
        lower: [-2.5]
        upper: [2.5]
      shapes:
        - type: capsule
          radius: 0.1
          length: 0.4
          position: [0, 0, 0.2]
    - name: link5
      parent: link4
      joint: hinge
      axis: [1, 0, 0]
      position: [0, 0, 0.2]
      yaw: 0.7853981633974483
      limits:
        lower: [-2.5]
        upper: [2.5]
      shapes:
        - type: capsule
          radius: 0.1
          length: 0.4
          position: [0, 0, 0.2]
    - name: link6
      parent: link5
      joint: hinge
      axis: [1, 0, 0]
      position: [0, 0, 0.2]
      yaw: 0.7853981633974483
      limits:
        lower: [-2.5]
        upper: [2.5]
      shapes:
        - type: capsule
          radius: 0.1
          length: 0.4
          position: [0, 0, 0.2]
    - name: link7
      parent: link6
      joint: hinge
      axis: [1, 0, 0]
      position: [0, 0, 0.2]
      yaw: 0.7853981633974483
      limits:
        lower: [-2.5]
        upper: [2.5]
      shapes:
        - type: capsule
          radius: 0.1
          length: 0.4
          position: [0, 0, 0.2]
  end_effector:
    link: link7
    point: [0, 0, 0.3]
