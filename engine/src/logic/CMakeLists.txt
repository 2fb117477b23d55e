target_sources(lgp_logic PRIVATE
  sexpr.cpp domain.cpp domain_reader.cpp problem.cpp problem_reader.cpp state.cpp state_index.cpp
  ground_action.cpp compiled_action.cpp grounder.cpp atom_join.cpp bit_join.cpp)
