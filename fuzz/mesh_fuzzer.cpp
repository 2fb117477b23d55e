// libFuzzer target: the mesh path of the scene loader for an OBJ file: assimp's import and our
// conversion to a TriangleMesh (loadMeshFromMemory shares it with loadMesh), then what the scene
// checks read of a mesh shape: bounds, half extents, top and bottom, support area, volume. The
// conversion to FCL's convex hull (collision.cpp) is not reached. Any exception other than
// lgp::InputError, any non-finite extent and any crash or sanitizer report in our code is a
// finding (assimp itself is not instrumented).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/geom/shape.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const auto shape =
        lgp::geom::Shape::fromMesh(lgp::geom::loadMeshFromMemory(bytes, "obj", "fuzz-mesh.obj"));
    const bool finite = shape.mesh->lower().allFinite() && shape.mesh->upper().allFinite() &&
                        shape.halfExtents().allFinite() && std::isfinite(shape.topHeight()) &&
                        std::isfinite(shape.bottomDepth()) &&
                        shape.supportHalfExtents().allFinite() && std::isfinite(shape.volume());
    if (!finite) __builtin_trap();
  } catch (const lgp::InputError&) {
  }
  return 0;
}
