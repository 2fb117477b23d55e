# Scene format (load.cpp is the only file that includes yaml-cpp, urdf.cpp the only one that
# includes urdfdom), validation, writer, kinematic model of a scene, overlaps of its bodies, and the
# random tower problem generator.
target_sources(lgp_engine PRIVATE scene.cpp load.cpp validate.cpp write.cpp kinematics.cpp
                                  overlap.cpp generator.cpp unclosed_quote.cpp urdf.cpp)
