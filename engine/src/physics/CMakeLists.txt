# Bullet (double precision, libbullet-dev, pkg-config bullet-float64) is linked PRIVATE in
# engine/CMakeLists.txt; only simulate.cpp includes its headers and gets its flags.
target_sources(lgp_engine PRIVATE body.cpp equilibrium.cpp options.cpp simulate.cpp)
set_source_files_properties(simulate.cpp TARGET_DIRECTORY lgp_engine PROPERTIES
  INCLUDE_DIRECTORIES "${BULLET_INCLUDE_DIRS}"
  COMPILE_OPTIONS "${BULLET_CFLAGS_OTHER}")
