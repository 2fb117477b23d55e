#pragma once
// A mesh on the GPU: one VAO + vertex and index buffers in the Vertex layout of primitives.hpp
// (attribute 0 position, 1 normal, 2 capsule shift).

#include "gl.hpp"
#include "primitives.hpp"

namespace lgp::render::detail {

class GpuMesh {
 public:
  /// Uploads g; leaves the VAO and array-buffer bindings as they were.
  explicit GpuMesh(const Geometry& g);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  /// Binds the VAO and draws all triangles (the caller restores VAO 0 afterwards).
  void draw() const;

 private:
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  GLsizei indexCount_ = 0;
};

}  // namespace lgp::render::detail
