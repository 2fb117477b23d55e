#include "lgp/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl.hpp"
#include "gl_state.hpp"
#include "gpu_mesh.hpp"
#include "primitives.hpp"
#include "shader_program.hpp"

namespace lgp::render {
namespace {

using detail::Geometry;
using detail::GpuMesh;
using detail::ShaderProgram;

Eigen::Vector3f srgbFromLinear(const Eigen::Vector3f& c) {
  Eigen::Vector3f out;
  for (int i = 0; i < 3; ++i) {
    const float x = std::clamp(c[i], 0.f, 1.f);
    out[i] = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
  }
  return out;
}

Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& centre,
                       const Eigen::Vector3f& upHint) {
  const Eigen::Vector3f f = (centre - eye).normalized();
  Eigen::Vector3f up = upHint;
  if (std::abs(f.dot(up)) > 0.99f) up = Eigen::Vector3f::UnitX();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f V = Eigen::Matrix4f::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(eye);
  V(1, 3) = -u.dot(eye);
  V(2, 3) = f.dot(eye);
  return V;
}

Eigen::Matrix4f ortho(float halfWidth, float nearZ, float farZ) {
  Eigen::Matrix4f P = Eigen::Matrix4f::Identity();
  P(0, 0) = 1.f / halfWidth;
  P(1, 1) = 1.f / halfWidth;
  P(2, 2) = -2.f / (farZ - nearZ);
  P(2, 3) = -(farZ + nearZ) / (farZ - nearZ);
  return P;
}

// How the vertex shader places one item: local scale, capsule shift, pose, normal matrix.
struct ItemTransform {
  Eigen::Vector3f scale, shift;
  Eigen::Matrix4f model;
  Eigen::Matrix3f normalMatrix;
};

ItemTransform transformOf(const DrawItem& item) {
  ItemTransform t;
  const Eigen::Vector3f& s = item.size;
  t.shift = Eigen::Vector3f::Zero();
  switch (item.primitive) {
    case Primitive::Box:
      t.scale = s;
      break;
    case Primitive::Cylinder:
      t.scale = Eigen::Vector3f(s.x(), s.x(), s.y());
      break;
    case Primitive::Sphere:
      t.scale = Eigen::Vector3f::Constant(s.x());
      break;
    case Primitive::Capsule:
      t.scale = Eigen::Vector3f::Constant(s.x());
      t.shift = Eigen::Vector3f(0.f, 0.f, 0.5f * s.y());
      break;
    case Primitive::Mesh:
      t.scale = s;
      break;
  }
  const Eigen::Affine3f pose = item.pose();
  t.model = pose.matrix();
  // Guard zero sizes: the normal matrix needs 1/scale, and a flat item still needs a normal.
  const Eigen::Vector3f inv =
      t.scale.unaryExpr([](float x) { return std::abs(x) > 1e-9f ? 1.f / x : 1e9f; });
  t.normalMatrix = pose.linear() * inv.asDiagonal();
  return t;
}

}  // namespace

struct Renderer::Impl {
  RendererOptions options;
  std::string defines(bool shadows) const {
    return "#define LGP_SHADOWS " + std::to_string(shadows ? 1 : 0) + "\n#define LGP_PCF_TAPS " +
           std::to_string(options.softShadows ? 4 : 1) + "\n";
  }
  // [0] without, [1] with shadow lookups (see common.frag.glsl for why two programs).
  ShaderProgram meshPrograms[2] = {
      {{"mesh.vert.glsl", "common.frag.glsl", "mesh.frag.glsl"}, defines(false)},
      {{"mesh.vert.glsl", "common.frag.glsl", "mesh.frag.glsl"}, defines(true)}};
  ShaderProgram gridPrograms[2] = {
      {{"grid.vert.glsl", "common.frag.glsl", "grid.frag.glsl"}, defines(false)},
      {{"grid.vert.glsl", "common.frag.glsl", "grid.frag.glsl"}, defines(true)}};
  ShaderProgram shadowProgram{"mesh.vert.glsl", "shadow.frag.glsl"};
  ShaderProgram lineProgram{
      {"line.vert.glsl", "line.geom.glsl", "common.frag.glsl", "line.frag.glsl"}, defines(false)};
  // Lines: one stream buffer refilled per render (position, colour, width per vertex).
  GLuint lineVao = 0, lineVbo = 0;
  std::vector<float> lineVertices;
  // Indexed by Primitive (Box, Cylinder, Sphere, Capsule).
  std::vector<std::unique_ptr<GpuMesh>> primitives;
  std::vector<std::unique_ptr<GpuMesh>> meshes;
  std::unique_ptr<GpuMesh> groundQuad;
  GLuint shadowFbo = 0, shadowTexture = 0;
  // What the shadow map holds: the light matrix and every caster's shape and pose. Orbiting the
  // camera changes none of it, so the shadow pass is skipped while this stays equal.
  std::vector<float> shadowKey;

  explicit Impl(const RendererOptions& o) : options(o) {
    options.shadowMapSize = std::max(options.shadowMapSize, 16);
    primitives.push_back(std::make_unique<GpuMesh>(detail::makeBox()));
    primitives.push_back(std::make_unique<GpuMesh>(detail::makeCylinder(48)));
    primitives.push_back(std::make_unique<GpuMesh>(detail::makeSphere(40, 20)));
    primitives.push_back(std::make_unique<GpuMesh>(detail::makeCapsule(40, 20)));
    Geometry quad;
    for (auto [x, y] : {std::pair{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}})
      quad.vertices.push_back({{x, y, 0.f}, {0.f, 0.f, 1.f}, 0.f});
    quad.indices = {0, 1, 2, 0, 2, 3};
    groundQuad = std::make_unique<GpuMesh>(quad);
    createShadowMap();
    createLineBuffer();
  }

  ~Impl() {
    glDeleteFramebuffers(1, &shadowFbo);
    glDeleteTextures(1, &shadowTexture);
    glDeleteVertexArrays(1, &lineVao);
    glDeleteBuffers(1, &lineVbo);
  }

  static constexpr int kLineFloats = 8;  // x y z, r g b a, width

  void createLineBuffer() {
    glGenVertexArrays(1, &lineVao);
    glBindVertexArray(lineVao);
    glGenBuffers(1, &lineVbo);
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo);
    const auto stride = static_cast<GLsizei>(kLineFloats * sizeof(float));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(7 * sizeof(float)));
    glBindVertexArray(0);
  }

  // Draws the line sets with onTop == top as segments; returns the draw calls made (0 or 1).
  int drawLines(const DrawList& scene, bool top, const Eigen::Matrix4f& viewProj, int width,
                int height) {
    lineVertices.clear();
    auto vertex = [&](const Eigen::Vector3f& p, const LineSet& l) {
      lineVertices.insert(lineVertices.end(), {p.x(), p.y(), p.z(), l.colour.x(), l.colour.y(),
                                               l.colour.z(), l.colour.w(), std::max(l.width, 1.f)});
    };
    for (const LineSet& l : scene.lines) {
      if (l.onTop != top) continue;
      const int n = static_cast<int>(l.points.size());
      if (l.strip) {
        for (int i = 0; i + 1 < n; ++i) {
          vertex(l.points[i], l);
          vertex(l.points[i + 1], l);
        }
      } else {
        for (int i = 0; i + 1 < n; i += 2) {
          vertex(l.points[i], l);
          vertex(l.points[i + 1], l);
        }
      }
    }
    if (lineVertices.empty()) return 0;
    lineProgram.use();
    lineProgram.set("u_viewProj", viewProj);
    glUniform2f(lineProgram.location("u_viewport"), static_cast<float>(width),
                static_cast<float>(height));
    glBindVertexArray(lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lineVertices.size() * sizeof(float)),
                 lineVertices.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lineVertices.size() / kLineFloats));
    return 1;
  }

  void createShadowMap() {
    GLint previousTexture = 0, previousFbo = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFbo);
    const int n = options.shadowMapSize;
    glGenTextures(1, &shadowTexture);
    glBindTexture(GL_TEXTURE_2D, shadowTexture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                 nullptr);
    // Hardware comparison + linear filtering: each lookup is already a 2x2 PCF.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &shadowFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTexture, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previousFbo));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousTexture));
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("Renderer: shadow map framebuffer incomplete");
  }

  const GpuMesh* meshFor(const DrawItem& item) const {
    if (item.primitive != Primitive::Mesh)
      return primitives[static_cast<int>(item.primitive)].get();
    if (item.mesh < 0 || item.mesh >= static_cast<int>(meshes.size())) return nullptr;
    return meshes[item.mesh].get();
  }
};

Renderer::Renderer(const RendererOptions& options) {
  detail::GlStateGuard guard;  // construction binds buffers and textures; give them back
  impl_ = std::make_unique<Impl>(options);
}

Renderer::~Renderer() = default;

int Renderer::addMesh(const MeshData& mesh) {
  Geometry g = detail::makeFlatMesh(mesh);  // validates before touching GL
  detail::GlStateGuard guard;
  impl_->meshes.push_back(std::make_unique<GpuMesh>(g));
  return static_cast<int>(impl_->meshes.size()) - 1;
}

int Renderer::meshCount() const { return static_cast<int>(impl_->meshes.size()); }

void Renderer::render(const DrawList& scene, const Camera& camera, Framebuffer& target) {
  detail::GlStateGuard guard;
  target.bind();
  render(scene, camera, target.width(), target.height());
}

void Renderer::render(const DrawList& scene, const Camera& camera, int width, int height) {
  detail::GlStateGuard guard;
  Impl& r = *impl_;
  stats_ = {};
  width = std::max(width, 1);
  height = std::max(height, 1);
  GLint targetFbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &targetFbo);

  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_FRAMEBUFFER_SRGB);  // the shaders encode sRGB themselves
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glFrontFace(GL_CCW);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);

  // Split items: solids (and selected) first in list order, ghosts after, far to near.
  std::vector<int> solids, ghosts;
  for (int i = 0; i < static_cast<int>(scene.items.size()); ++i) {
    if (!r.meshFor(scene.items[i])) {
      ++stats_.skippedItems;
      continue;
    }
    (scene.items[i].style == Style::Ghost ? ghosts : solids).push_back(i);
  }
  stats_.solidItems = static_cast<int>(solids.size());
  stats_.ghostItems = static_cast<int>(ghosts.size());

  // Key light: an orthographic box around the scene and its shadow on the ground.
  const Eigen::Vector3f toLight = -scene.lightDirection.normalized();
  Bounds receivers = scene.bounds();
  const bool shadows = scene.shadows && !solids.empty() && toLight.z() > 1e-3f;
  Eigen::Matrix4f lightViewProj = Eigen::Matrix4f::Identity();
  float shadowNormalOffset = 0.f;
  if (shadows) {
    const Bounds casters = receivers;
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector3f p;
      for (int k = 0; k < 3; ++k) p[k] = (corner >> k & 1) ? casters.max[k] : casters.min[k];
      if (p.z() > 0.f) receivers.extend(p - (p.z() / toLight.z()) * toLight);  // onto z = 0
    }
    const Eigen::Vector3f centre = receivers.centre();
    const float radius = std::max(0.5f * receivers.extent().norm(), 0.05f);
    lightViewProj = ortho(radius, 0.f, 4.f * radius) *
                    lookAt(centre + 2.f * radius * toLight, centre, Eigen::Vector3f::UnitZ());
    shadowNormalOffset = 1.5f * 2.f * radius / static_cast<float>(r.options.shadowMapSize);

    std::vector<float> key(lightViewProj.data(), lightViewProj.data() + 16);
    key.reserve(16 + 12 * solids.size());
    for (int i : solids) {
      const DrawItem& item = scene.items[i];
      key.insert(key.end(), {static_cast<float>(item.primitive), static_cast<float>(item.mesh)});
      key.insert(key.end(), item.size.data(), item.size.data() + 3);
      key.insert(key.end(), item.position.data(), item.position.data() + 3);
      key.insert(key.end(), item.rotation.coeffs().data(), item.rotation.coeffs().data() + 4);
    }
    stats_.shadowMapReused = key == r.shadowKey;
    r.shadowKey = std::move(key);
  }
  if (shadows && !stats_.shadowMapReused) {
    glBindFramebuffer(GL_FRAMEBUFFER, r.shadowFbo);
    glViewport(0, 0, r.options.shadowMapSize, r.options.shadowMapSize);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_CULL_FACE);  // open meshes cast shadows too
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.f, 4.f);  // slope-scaled bias against acne
    r.shadowProgram.use();
    r.shadowProgram.set("u_viewProj", lightViewProj);
    for (int i : solids) {
      const DrawItem& item = scene.items[i];
      const ItemTransform t = transformOf(item);
      r.shadowProgram.set("u_model", t.model);
      r.shadowProgram.set("u_scale", t.scale);
      r.shadowProgram.set("u_shift", t.shift);
      r.meshFor(item)->draw();
      ++stats_.drawCalls;
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(targetFbo));
  }

  glViewport(0, 0, width, height);
  const Eigen::Vector3f bg = srgbFromLinear(scene.background);
  glClearColor(bg.x(), bg.y(), bg.z(), 1.f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const Eigen::Matrix4f view = camera.view();
  const Eigen::Matrix4f viewProj = camera.projection(aspect) * view;
  const Eigen::Vector3f eye = camera.eye();
  glActiveTexture(GL_TEXTURE1);  // unit 0 stays ImGui's
  glBindTexture(GL_TEXTURE_2D, r.shadowTexture);
  auto setFrameUniforms = [&](ShaderProgram& p) {
    p.use();
    p.set("u_viewProj", viewProj);
    p.set("u_lightViewProj", lightViewProj);
    p.set("u_shadowMap", 1);
    p.set("u_shadowTexel", 1.f / static_cast<float>(r.options.shadowMapSize));
    p.set("u_shadowNormalOffset", shadowNormalOffset);
    p.set("u_toLight", toLight);
  };
  ShaderProgram& meshProgram = r.meshPrograms[shadows ? 1 : 0];
  auto drawItem = [&](const DrawItem& item, float alpha) {
    const ItemTransform t = transformOf(item);
    ShaderProgram& p = meshProgram;
    p.set("u_model", t.model);
    p.set("u_scale", t.scale);
    p.set("u_shift", t.shift);
    p.set("u_normalMatrix", t.normalMatrix);
    p.set("u_colour", Eigen::Vector4f(item.colour.x(), item.colour.y(), item.colour.z(), alpha));
    p.set("u_style", static_cast<int>(item.style));
    // Primitives are closed: skip their back faces. User meshes may be open: draw both sides.
    if (item.primitive == Primitive::Mesh)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    r.meshFor(item)->draw();
    ++stats_.drawCalls;
  };

  // Opaque pass.
  setFrameUniforms(meshProgram);
  meshProgram.set("u_eye", eye);
  glCullFace(GL_BACK);
  for (int i : solids) drawItem(scene.items[i], 1.f);

  // Ground: tested against solids, blended into the background, writes no depth so ghosts
  // below it are still drawn.
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (scene.grid) {
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    const float fadeRadius = std::max(4.f, 4.f * camera.distance);
    const Eigen::Vector2f centre = camera.target.head<2>();
    const Eigen::Vector2f outerMin = centre.array() - fadeRadius,
                          outerMax = centre.array() + fadeRadius;
    // A 3 x 3 split of the ground square: only the cell under the shadow receivers samples the
    // shadow map (llvmpipe would pay for the lookups on every ground pixel otherwise). Full
    // shared edges between cells, no T-junctions, so no cracks.
    Eigen::Vector2f innerMin = outerMin, innerMax = outerMin;  // empty: no shadowed cell
    if (shadows) {
      innerMin = receivers.min.head<2>().cwiseMax(outerMin).cwiseMin(outerMax);
      innerMax = receivers.max.head<2>().cwiseMax(outerMin).cwiseMin(outerMax);
    }
    const float xs[4] = {outerMin.x(), innerMin.x(), innerMax.x(), outerMax.x()};
    const float ys[4] = {outerMin.y(), innerMin.y(), innerMax.y(), outerMax.y()};
    for (int pass = 0; pass < 2; ++pass) {
      ShaderProgram& p = r.gridPrograms[pass];
      setFrameUniforms(p);
      p.set("u_step", std::max(scene.gridStep, 1e-4f));
      p.set("u_fadeRadius", fadeRadius);
      glUniform2f(p.location("u_fadeCentre"), centre.x(), centre.y());
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          const bool shadowedCell = i == 1 && j == 1;
          if (shadowedCell != (pass == 1) || xs[i] >= xs[i + 1] || ys[j] >= ys[j + 1]) continue;
          glUniform4f(p.location("u_rect"), xs[i], ys[j], xs[i + 1], ys[j + 1]);
          r.groundQuad->draw();
          ++stats_.drawCalls;
        }
    }
  }

  // Lines over solids and ground, depth-tested, writing no depth (blended, alpha < 1 allowed).
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  stats_.drawCalls += r.drawLines(scene, false, viewProj, width, height);

  // Ghosts: far to near (stable on ties, so the order is deterministic), no depth write.
  if (!ghosts.empty()) {
    std::vector<float> depth(scene.items.size(), 0.f);
    for (int i : ghosts) depth[i] = (view * scene.items[i].position.homogeneous()).z();
    std::stable_sort(ghosts.begin(), ghosts.end(),
                     [&](int a, int b) { return depth[a] < depth[b]; });  // more negative = farther
    glDepthMask(GL_FALSE);
    setFrameUniforms(meshProgram);
    meshProgram.set("u_eye", eye);
    for (int i : ghosts) {
      const DrawItem& item = scene.items[i];
      drawItem(item, item.colour.w() < 1.f ? item.colour.w() : 0.35f);
    }
  }

  // Markers that must show through everything: last, without the depth test.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  stats_.drawCalls += r.drawLines(scene, true, viewProj, width, height);
}

}  // namespace lgp::render
