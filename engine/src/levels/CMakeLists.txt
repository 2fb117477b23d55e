target_sources(lgp_engine PRIVATE
  structure.cpp planar_chain.cpp footprint.cpp objective.cpp end_space.cpp psi_terms.cpp
  stability.cpp non_penetration.cpp reach.cpp reach_term.cpp motion.cpp motion_world.cpp
  motion_skeleton.cpp motion_terms.cpp motion_start.cpp motion_explain.cpp symbolic.cpp inspect.cpp
  bound.cpp motion_check.cpp)
