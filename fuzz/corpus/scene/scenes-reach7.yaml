# reach7: the successor library's (rai) KOMO reaching test (its test/KOMO/komo/test.g) in this
# format, for `lgp bench reach` (docs/komo.md, docs/benchmarks.md). A chain of seven hinge joints
# (about x) on a stem whose frame is 1 m high (a capsule 2 m long, radius 0.1, centred there): the
# first joint sits on top of the stem at z = 2, turned by 90 degrees about x (the chain starts
# horizontal, along -y); each link a capsule of length 0.4 and radius 0.1 centred 0.2 m beyond its
# joint, the next joint 0.2 m beyond that centre (rai's B and A offsets of 0.2 m) and turned by
# 45 degrees about z; the end effector 0.3 m beyond the last link's centre. The benchmark moves it
# onto the target point (1, -0.5, 1) past the obstacle sphere. No objects: the scene is for motion
# only (the floor is its build site). Format: docs/scene-format.md.
name: reach7
domain: ../domains/tower.pddl
tables:
  - name: floor
    size: [4, 4, 0.05]
    position: [0, 0, -0.125]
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
      position: [0, 0, 1]
      shapes:
        - type: capsule
          radius: 0.1
          length: 2
    - name: link1
      parent: stem
      joint: hinge
      axis: [1, 0, 0]
      position: [0, 0, 1]
      quat: [0.7071067811865476, 0.7071067811865476, 0, 0]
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
      position: [0, 0, 0.4]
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
      position: [0, 0, 0.4]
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
      position: [0, 0, 0.4]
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
      position: [0, 0, 0.4]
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
      position: [0, 0, 0.4]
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
      position: [0, 0, 0.4]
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
    point: [0, 0, 0.5]
