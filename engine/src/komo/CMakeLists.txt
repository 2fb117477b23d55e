# KOMO: k-order motion optimization across kinematic switches (docs/komo.md). Uses core, kin,
# collision and optim only.
target_sources(lgp_engine PRIVATE
  path.cpp
  coordinate_features.cpp
  kinematic_features.cpp
  collision_feature.cpp
  problem.cpp
  solve.cpp)
