target_sources(lgp_engine PRIVATE
  problem.cpp
  options.cpp
  report.cpp
  solver.cpp
  newton_system.cpp
  gram_assembler.cpp
  banded_cholesky.cpp
  test_problems.cpp
  trajectory_problem.cpp)
# The two hot kernels (Newton-matrix assembly, band Cholesky): let multiply-adds fuse. ISO C++
# mode (-std=c++20) otherwise forbids contraction, and the AVX2 clone would not use FMA.
set_source_files_properties(gram_assembler.cpp banded_cholesky.cpp
  TARGET_DIRECTORY lgp_engine PROPERTIES COMPILE_OPTIONS -ffp-contract=fast)
