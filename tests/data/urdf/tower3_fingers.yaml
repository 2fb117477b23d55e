# tower3-fingers: tower3 (the minimal tower problem), a board on two cylinders. Two cylinders and a board lie on
# the table; the highest stable construction on the build table is the board resting on both
# cylinders (depth 1, two supporters). Format: docs/scene-format.md.
name: tower3-fingers
domain: ../../../assets/domains/tower.pddl
objective:
  type: tower               # the paper's parameters (appendix A); all are the defaults
  support_precision: 10
  spread_weight: 0.3
  centring_weight_single: 1
  centring_weight_several: 0.1
  support_reward: 0.2
  depth_reward: 10
tables:                     # box slabs 5 cm thick, tops at z = 0.6 m
  - name: table
    size: [1.2, 0.8, 0.05]
    position: [0, 0, 0.575]
  - name: build_table
    size: [0.6, 0.6, 0.05]
    position: [1.3, 0, 0.575]
    build_site: true
objects:                    # centres in the world frame; z = table top + half the height
  - name: cyl1
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.35, 0.2, 0.7]
    on: table
  - name: cyl2
    kind: cylinder
    radius: 0.05
    height: 0.2
    position: [-0.35, -0.2, 0.7]
    on: table
  - name: board1
    kind: board
    size: [0.3, 0.5, 0.02]
    position: [0.2, 0, 0.61]
    on: table
robot:                    # paper.urdf with fingers under the hand (paper_fingers.urdf)
  urdf: paper_fingers.urdf
  base_pose: {position: [0.5, 0, 1.6]}
  end_effector: {link: hand, point: [0, 0, -0.17]}
planner:
  rollouts: 100
  seed: 0
  threads: 1
  seconds: 60
  max_depth: 100
