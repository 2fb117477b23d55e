#pragma once
// A linked GL program built from embedded shader files, with cached uniform locations.

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <string_view>
#include <unordered_map>

#include "gl.hpp"

namespace lgp::render::detail {

class ShaderProgram {
 public:
  /// Compiles and links the named embedded files; the stage of each comes from its name
  /// (".vert.glsl" / ".geom.glsl" / ".frag.glsl"). Several files of one stage link together,
  /// which is how the fragment shaders share common.frag.glsl. defines ("#define X 1\n" lines)
  /// go right after each file's #version line. Throws std::runtime_error with the info log.
  ShaderProgram(std::initializer_list<std::string_view> files, const std::string& defines = "");
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  /// -1 when the uniform is absent or optimised out (GL then ignores the set).
  GLint location(const char* name);

  void set(const char* name, int v) { glUniform1i(location(name), v); }
  void set(const char* name, float v) { glUniform1f(location(name), v); }
  void set(const char* name, const Eigen::Vector3f& v) {
    glUniform3fv(location(name), 1, v.data());
  }
  void set(const char* name, const Eigen::Vector4f& v) {
    glUniform4fv(location(name), 1, v.data());
  }
  void set(const char* name, const Eigen::Matrix3f& m) {
    glUniformMatrix3fv(location(name), 1, GL_FALSE, m.data());  // Eigen is column-major, as GL
  }
  void set(const char* name, const Eigen::Matrix4f& m) {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, m.data());
  }

 private:
  GLuint program_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace lgp::render::detail
