#include "shader_program.hpp"

#include <stdexcept>
#include <vector>

#include "shader_sources.hpp"

namespace lgp::render::detail {
namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  if (isProgram)
    glGetProgramInfoLog(object, length, nullptr, log.data());
  else
    glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

GLenum stageOf(std::string_view file) {
  if (file.ends_with(".vert.glsl")) return GL_VERTEX_SHADER;
  if (file.ends_with(".frag.glsl")) return GL_FRAGMENT_SHADER;
  if (file.ends_with(".geom.glsl")) return GL_GEOMETRY_SHADER;
  throw std::runtime_error("shader '" + std::string(file) +
                           "': name must end in .vert.glsl, .geom.glsl or .frag.glsl");
}

}  // namespace

ShaderProgram::ShaderProgram(std::initializer_list<std::string_view> files,
                             const std::string& defines) {
  std::vector<GLuint> shaders;
  std::string names;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (std::string_view file : files) {
    names += (names.empty() ? "" : ", ") + std::string(file);
    const char* source = findShaderSource(file);
    if (!source) {
      cleanup();
      throw std::runtime_error("shader '" + std::string(file) + "' is not embedded in lgp_render");
    }
    GLuint shader = glCreateShader(stageOf(file));
    shaders.push_back(shader);
    // #version must stay first: split after it, insert the defines, and reset line numbers so
    // compiler messages still point into the file.
    const std::string_view text(source);
    const std::size_t eol = text.find('\n');
    const std::string head(text.substr(0, eol == std::string_view::npos ? text.size() : eol + 1));
    const std::string mid = defines.empty() ? "" : defines + "#line 2\n";
    const char* rest = source + head.size();
    const char* parts[3] = {head.c_str(), mid.c_str(), rest};
    glShaderSource(shader, 3, parts, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      std::string log = infoLog(shader, false);
      cleanup();
      throw std::runtime_error("compiling shader " + std::string(file) + ":\n" + log);
    }
  }
  program_ = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program_, s);
  glLinkProgram(program_);
  cleanup();  // the program keeps what it needs
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = infoLog(program_, true);
    glDeleteProgram(program_);
    throw std::runtime_error("linking shaders " + names + ":\n" + log);
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

GLint ShaderProgram::location(const char* name) {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  GLint loc = glGetUniformLocation(program_, name);
  locations_.emplace(name, loc);
  return loc;
}

}  // namespace lgp::render::detail
