# LGP Workbench scene: the format is described in docs/scene-format.md.
name: random100_seed1
domain: ../domains/tower.pddl
objective:
  type: tower
  support_precision: 10
  spread_weight: 0.3
  centring_weight_single: 1
  centring_weight_several: 0.1
  support_reward: 0.2
  formulation: stable
  stability_margin: 0.01
  clearance: 0.002
  depth_reward: 10
tables:
  - name: table
    size: [2.77, 2.76, 0.05]
    position: [0, 0, 0.575]
  - name: build_table
    size: [0.6, 0.6, 0.05]
    position: [2.09, 0, 0.575]
    build_site: true
objects:
  - name: cyl1
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.7448, 0.7877, 0.7]
    on: table
  - name: cyl2
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.8803, 0.7928, 0.7]
    on: table
  - name: board1
    kind: board
    size: [0.151, 0.437, 0.02]
    position: [0.7449, -0.3295, 0.61]
    on: table
  - name: cyl3
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [1.0165, 0.7861, 0.7]
    on: table
  - name: board2
    kind: board
    size: [0.19, 0.13, 0.02]
    position: [-0.0568, 0.8012, 0.61]
    on: table
  - name: board3
    kind: board
    size: [0.4, 0.259, 0.02]
    position: [-1.122, 0.5582, 0.61]
    on: table
  - name: cyl4
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [1.1569, 0.8004, 0.7]
    on: table
  - name: cyl5
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-1.2654, 0.9739, 0.7]
    on: table
  - name: board4
    kind: board
    size: [0.138, 0.467, 0.02]
    position: [0.2215, -0.3419, 0.61]
    on: table
  - name: board5
    kind: board
    size: [0.171, 0.262, 0.02]
    position: [0.8674, 0.1145, 0.61]
    on: table
  - name: cyl6
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-1.1069, 0.9795, 0.7]
    on: table
  - name: board6
    kind: board
    size: [0.127, 0.241, 0.02]
    position: [-0.8036, 0.568, 0.61]
    on: table
  - name: board7
    kind: board
    size: [0.315, 0.561, 0.02]
    position: [0.5761, -0.9979, 0.61]
    on: table
  - name: board8
    kind: board
    size: [0.262, 0.519, 0.02]
    position: [-0.7835, -0.3178, 0.61]
    on: table
  - name: cyl7
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.9743, 0.9857, 0.7]
    on: table
  - name: board9
    kind: board
    size: [0.336, 0.276, 0.02]
    position: [0.1627, 0.1892, 0.61]
    on: table
  - name: cyl8
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.8419, 0.9646, 0.7]
    on: table
  - name: board10
    kind: board
    size: [0.244, 0.568, 0.02]
    position: [0.0576, -0.9986, 0.61]
    on: table
  - name: board11
    kind: board
    size: [0.356, 0.231, 0.02]
    position: [-0.3355, 0.5679, 0.61]
    on: table
  - name: cyl9
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.6981, 0.985, 0.7]
    on: table
  - name: board12
    kind: board
    size: [0.188, 0.13, 0.02]
    position: [0.1838, 0.8078, 0.61]
    on: table
  - name: board13
    kind: board
    size: [0.213, 0.424, 0.02]
    position: [0.9497, -0.3016, 0.61]
    on: table
  - name: cyl10
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.5681, 0.984, 0.7]
    on: table
  - name: cyl11
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.4331, 0.9632, 0.7]
    on: table
  - name: board14
    kind: board
    size: [0.399, 0.184, 0.02]
    position: [0.4454, 0.5423, 0.61]
    on: table
  - name: cyl12
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.2806, 0.9738, 0.7]
    on: table
  - name: board15
    kind: board
    size: [0.278, 0.144, 0.02]
    position: [-0.3148, 0.7992, 0.61]
    on: table
  - name: cyl13
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.1467, 0.9753, 0.7]
    on: table
  - name: cyl14
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.0138, 0.9737, 0.7]
    on: table
  - name: cyl15
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.1518, 0.984, 0.7]
    on: table
  - name: cyl16
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.284, 0.9724, 0.7]
    on: table
  - name: cyl17
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.4193, 0.9824, 0.7]
    on: table
  - name: board16
    kind: board
    size: [0.122, 0.148, 0.02]
    position: [-0.5773, 0.8006, 0.61]
    on: table
  - name: cyl18
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.5487, 0.9688, 0.7]
    on: table
  - name: cyl19
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.686, 0.9836, 0.7]
    on: table
  - name: cyl20
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.8282, 0.9759, 0.7]
    on: table
  - name: board17
    kind: board
    size: [0.144, 0.218, 0.02]
    position: [0.1193, 0.59, 0.61]
    on: table
  - name: cyl21
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.9919, 0.9695, 0.7]
    on: table
  - name: board18
    kind: board
    size: [0.266, 0.389, 0.02]
    position: [-0.8175, 0.1948, 0.61]
    on: table
  - name: board19
    kind: board
    size: [0.138, 0.548, 0.02]
    position: [1.134, -1.0334, 0.61]
    on: table
  - name: cyl22
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [1.1322, 0.9774, 0.7]
    on: table
  - name: cyl23
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [1.2454, 0.99, 0.7]
    on: table
  - name: cyl24
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-1.2588, 1.1263, 0.7]
    on: table
  - name: board20
    kind: board
    size: [0.223, 0.151, 0.02]
    position: [-1.2077, 0.8097, 0.61]
    on: table
  - name: board21
    kind: board
    size: [0.37, 0.54, 0.02]
    position: [-1.1249, -0.3161, 0.61]
    on: table
  - name: cyl25
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-1.128, 1.1202, 0.7]
    on: table
  - name: cyl26
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.9786, 1.1165, 0.7]
    on: table
  - name: cyl27
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.8526, 1.1215, 0.7]
    on: table
  - name: cyl28
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.7081, 1.1158, 0.7]
    on: table
  - name: cyl29
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.574, 1.1042, 0.7]
    on: table
  - name: cyl30
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.4279, 1.103, 0.7]
    on: table
  - name: cyl31
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.2907, 1.1049, 0.7]
    on: table
  - name: cyl32
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.1365, 1.1211, 0.7]
    on: table
  - name: cyl33
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.0082, 1.1208, 0.7]
    on: table
  - name: cyl34
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.1284, 1.1081, 0.7]
    on: table
  - name: cyl35
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.2653, 1.1183, 0.7]
    on: table
  - name: cyl36
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.4187, 1.1042, 0.7]
    on: table
  - name: board22
    kind: board
    size: [0.35, 0.112, 0.02]
    position: [0.4917, 0.8405, 0.61]
    on: table
  - name: cyl37
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.5507, 1.1243, 0.7]
    on: table
  - name: board23
    kind: board
    size: [0.278, 0.619, 0.02]
    position: [-0.6488, -0.9681, 0.61]
    on: table
  - name: board24
    kind: board
    size: [0.385, 0.327, 0.02]
    position: [-0.2198, 0.2284, 0.61]
    on: table
  - name: cyl38
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.696, 1.1091, 0.7]
    on: table
  - name: cyl39
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.8302, 1.1119, 0.7]
    on: table
  - name: board25
    kind: board
    size: [0.17, 0.647, 0.02]
    position: [-0.9077, -0.9844, 0.61]
    on: table
  - name: board26
    kind: board
    size: [0.305, 0.401, 0.02]
    position: [-1.1478, 0.198, 0.61]
    on: table
  - name: cyl40
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.9749, 1.1075, 0.7]
    on: table
  - name: board27
    kind: board
    size: [0.371, 0.272, 0.02]
    position: [0.5534, 0.2152, 0.61]
    on: table
  - name: cyl41
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [1.1317, 1.1111, 0.7]
    on: table
  - name: board28
    kind: board
    size: [0.346, 0.476, 0.02]
    position: [-0.421, -0.333, 0.61]
    on: table
  - name: cyl42
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [1.2538, 1.1101, 0.7]
    on: table
  - name: board29
    kind: board
    size: [0.136, 0.227, 0.02]
    position: [-0.0471, 0.5684, 0.61]
    on: table
  - name: cyl43
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-1.2578, 1.2576, 0.7]
    on: table
  - name: board30
    kind: board
    size: [0.145, 0.562, 0.02]
    position: [0.2883, -0.9912, 0.61]
    on: table
  - name: cyl44
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-1.1178, 1.2527, 0.7]
    on: table
  - name: cyl45
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.9668, 1.256, 0.7]
    on: table
  - name: cyl46
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.8369, 1.2613, 0.7]
    on: table
  - name: cyl47
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.6942, 1.2593, 0.7]
    on: table
  - name: cyl48
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.5528, 1.2439, 0.7]
    on: table
  - name: cyl49
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.4167, 1.2689, 0.7]
    on: table
  - name: board31
    kind: board
    size: [0.32, 0.471, 0.02]
    position: [-0.0488, -0.292, 0.61]
    on: table
  - name: cyl50
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.2661, 1.2493, 0.7]
    on: table
  - name: cyl51
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.1377, 1.2562, 0.7]
    on: table
  - name: cyl52
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.0052, 1.2669, 0.7]
    on: table
  - name: board32
    kind: board
    size: [0.273, 0.154, 0.02]
    position: [1.0761, 0.5906, 0.61]
    on: table
  - name: board33
    kind: board
    size: [0.377, 0.15, 0.02]
    position: [-0.8438, 0.8017, 0.61]
    on: table
  - name: board34
    kind: board
    size: [0.15, 0.233, 0.02]
    position: [-0.6164, 0.5619, 0.61]
    on: table
  - name: cyl53
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.1393, 1.2427, 0.7]
    on: table
  - name: board35
    kind: board
    size: [0.244, 0.561, 0.02]
    position: [0.8843, -0.9236, 0.61]
    on: table
  - name: board36
    kind: board
    size: [0.379, 0.571, 0.02]
    position: [-0.2893, -1.0221, 0.61]
    on: table
  - name: board37
    kind: board
    size: [0.205, 0.175, 0.02]
    position: [0.7758, 0.5439, 0.61]
    on: table
  - name: cyl54
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.2843, 1.2489, 0.7]
    on: table
  - name: board38
    kind: board
    size: [0.29, 0.447, 0.02]
    position: [0.4635, -0.3004, 0.61]
    on: table
  - name: cyl55
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.4076, 1.2528, 0.7]
    on: table
  - name: cyl56
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.5503, 1.2609, 0.7]
    on: table
  - name: cyl57
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.6999, 1.2477, 0.7]
    on: table
  - name: board39
    kind: board
    size: [0.193, 0.337, 0.02]
    position: [-0.5537, 0.2215, 0.61]
    on: table
  - name: cyl58
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.8405, 1.2654, 0.7]
    on: table
  - name: cyl59
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [0.9935, 1.243, 0.7]
    on: table
  - name: cyl60
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [1.11, 1.264, 0.7]
    on: table
  - name: board40
    kind: board
    size: [0.268, 0.68, 0.02]
    position: [-1.169, -0.9781, 0.61]
    on: table
robot:
  links:
    - name: base
      parent: world
      joint: trans3
      position: [1.59, 0, 1.6]
      limits:
        lower: [-3.18, -1.58, -0.8]
        upper: [1, 1.58, 2.5]
      shapes:
        - type: box
          size: [0.2, 0.2, 0.1]
    - name: arm1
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
        - type: box
          size: [0.08, 0.08, 0.02]
          position: [0, 0, -0.16]
planner:
  rollouts: 100
  seed: 1
  threads: 1
  seconds: 60
  max_depth: 100
