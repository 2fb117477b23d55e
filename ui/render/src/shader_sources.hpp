#pragma once
// Access to the shaders/ sources embedded at build time (embed_shaders.cmake).

#include <string_view>

namespace lgp::render::detail {

/// The source of an embedded shader by file name ("mesh.vert.glsl"), or nullptr.
const char* findShaderSource(std::string_view name);

}  // namespace lgp::render::detail
