#include "lgp/render/renderer.hpp"

#include <algorithm>
#include <array>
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
    case Primitive::kBox:
      t.scale = s;
      break;
    case Primitive::kCylinder:
      t.scale = Eigen::Vector3f(s.x(), s.x(), s.y());
      break;
    case Primitive::kSphere:
      t.scale = Eigen::Vector3f::Constant(s.x());
      break;
    case Primitive::kCapsule:
      t.scale = Eigen::Vector3f::Constant(s.x());
      t.shift = Eigen::Vector3f(0.f, 0.f, 0.5f * s.y());
      break;
    case Primitive::kMesh:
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
  ShaderProgram lineProgram{{"line.vert.glsl", "common.frag.glsl", "line.frag.glsl"},
                            defines(false)};
  // Lines: one stream buffer refilled per render, six vertices (two triangles) a segment.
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
  // With moving items: the shadow map of the others (kept while they and the light stay), and
  // the light's box, which holds still while the moving items stay inside it.
  GLuint staticShadowFbo = 0, staticShadowTexture = 0;
  std::vector<float> staticShadowKey;
  std::uint64_t staticShadowVersion = 0;  // grows with every redraw of the kept map
  // The texels of the shadow map the moving casters were drawn into last (x0, y0, x1, y1),
  // over the copy of the kept map of staticShadowVersion movingTexelsVersion: only those and
  // this frame's are copied back and drawn. Invalid: the whole map is copied.
  std::array<int, 4> movingTexels{};
  bool movingTexelsValid = false;
  std::uint64_t movingTexelsVersion = 0;
  Bounds lightBox;
  // With moving items: the picture of everything else (the items that do not move and the
  // ground, lit with the kept casters' shadows), colour and depth, for the view, size and
  // inputs in stillKey.
  GLuint stillFbo = 0, stillColour = 0, stillDepth = 0;
  int stillWidth = 0, stillHeight = 0;
  std::vector<float> stillKey;
  // glCopyImageSubData (GL 4.3 / ARB_copy_image) copies the kept shadow map as memory; a depth
  // blit draws it instead (several times slower on llvmpipe).
  bool copyImage = false;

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
    createShadowMap(shadowFbo, shadowTexture);
    createShadowMap(staticShadowFbo, staticShadowTexture);
    createLineBuffer();
    GLint major = 0, minor = 0, extensions = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    copyImage = major > 4 || (major == 4 && minor >= 3);
    glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
    for (GLint i = 0; i < extensions && !copyImage; ++i) {
      const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i));
      copyImage = e && std::string(e) == "GL_ARB_copy_image";
    }
  }

  ~Impl() {
    glDeleteFramebuffers(1, &shadowFbo);
    glDeleteTextures(1, &shadowTexture);
    glDeleteFramebuffers(1, &staticShadowFbo);
    glDeleteTextures(1, &staticShadowTexture);
    glDeleteFramebuffers(1, &stillFbo);
    glDeleteTextures(1, &stillColour);
    glDeleteRenderbuffers(1, &stillDepth);
    glDeleteVertexArrays(1, &lineVao);
    glDeleteBuffers(1, &lineVbo);
  }

  // Per vertex: this end (x y z), the other end (x y z), the corner (side, end), colour (r g b a)
  // and width; see line.vert.glsl.
  static constexpr int kLineFloats = 13;

  void createLineBuffer() {
    glGenVertexArrays(1, &lineVao);
    glBindVertexArray(lineVao);
    glGenBuffers(1, &lineVbo);
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo);
    const auto stride = static_cast<GLsizei>(kLineFloats * sizeof(float));
    const int sizes[5] = {3, 3, 2, 4, 1};
    int offset = 0;
    for (int a = 0; a < 5; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<void*>(offset * sizeof(float)));
      offset += sizes[a];
    }
    glBindVertexArray(0);
  }

  // Draws the line sets with onTop == top; returns the draw calls made (0 or 1).
  int drawLines(const DrawList& scene, bool top, const Eigen::Matrix4f& viewProj, int width,
                int height) {
    lineVertices.clear();
    auto segment = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b, const LineSet& l) {
      const float w = std::max(l.width, 1.f);
      // (side, end) of the two triangles' corners: a-, a+, b+ and a-, b+, b-.
      const float corners[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        const Eigen::Vector3f& p = c[1] < 0 ? a : b;
        const Eigen::Vector3f& q = c[1] < 0 ? b : a;
        lineVertices.insert(lineVertices.end(),
                            {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), c[0], c[1], l.colour.x(),
                             l.colour.y(), l.colour.z(), l.colour.w(), w});
      }
    };
    for (const LineSet& l : scene.lines) {
      if (l.onTop != top) continue;
      const int n = static_cast<int>(l.points.size());
      const int step = l.strip ? 1 : 2;
      for (int i = 0; i + 1 < n; i += step) segment(l.points[i], l.points[i + 1], l);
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
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(lineVertices.size() / kLineFloats));
    return 1;
  }

  // The still picture's buffers at width x height (made or resized when needed; the caller
  // restores the texture, renderbuffer and framebuffer bindings). Its depth is the format of
  // Framebuffer's, so the two blit into each other.
  void ensureStillCache(int width, int height) {
    if (stillFbo != 0 && stillWidth == width && stillHeight == height) return;
    if (stillFbo == 0) {
      glGenTextures(1, &stillColour);
      glGenRenderbuffers(1, &stillDepth);
      glGenFramebuffers(1, &stillFbo);
    }
    glBindTexture(GL_TEXTURE_2D, stillColour);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindRenderbuffer(GL_RENDERBUFFER, stillDepth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, stillFbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, stillColour, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, stillDepth);
    stillWidth = width;
    stillHeight = height;
    stillKey.clear();
  }

  void createShadowMap(GLuint& shadowFbo, GLuint& shadowTexture) {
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
    if (item.primitive != Primitive::kMesh)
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
    (scene.items[i].style == Style::kGhost ? ghosts : solids).push_back(i);
  }
  stats_.solidItems = static_cast<int>(solids.size());
  stats_.ghostItems = static_cast<int>(ghosts.size());

  // Key light: an orthographic box around the scene and its shadow on the ground.
  const Eigen::Vector3f toLight = -scene.lightDirection.normalized();
  Bounds receivers = scene.bounds();
  const bool shadows = scene.shadows && !solids.empty() && toLight.z() > 1e-3f;
  Eigen::Matrix4f lightViewProj = Eigen::Matrix4f::Identity();
  float shadowNormalOffset = 0.f;
  const bool anyMoving =
      std::any_of(solids.begin(), solids.end(), [&](int i) { return scene.items[i].moving; });
  if (shadows) {
    const Bounds casters = receivers;
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector3f p;
      for (int k = 0; k < 3; ++k) p[k] = (corner >> k & 1) ? casters.max[k] : casters.min[k];
      if (p.z() > 0.f) receivers.extend(p - (p.z() / toLight.z()) * toLight);  // onto z = 0
    }
    if (anyMoving) {
      // While items move, a light box that stays put as long as they stay inside it (grown by
      // a tenth on each side when it must change) and is not much larger than needed: the
      // shadow map of the others then stays valid from one frame to the next.
      const Bounds& box = r.lightBox;
      const bool inside = !box.empty() && (receivers.min.array() >= box.min.array()).all() &&
                          (receivers.max.array() <= box.max.array()).all() &&
                          box.extent().norm() <= 1.5f * receivers.extent().norm();
      if (!inside) {
        const Eigen::Vector3f grow = 0.1f * receivers.extent();
        r.lightBox = receivers;
        r.lightBox.min -= grow;
        r.lightBox.max += grow;
      }
      receivers = r.lightBox;
    }
    const Eigen::Vector3f centre = receivers.centre();
    const float radius = std::max(0.5f * receivers.extent().norm(), 0.05f);
    lightViewProj = ortho(radius, 0.f, 4.f * radius) *
                    lookAt(centre + 2.f * radius * toLight, centre, Eigen::Vector3f::UnitZ());
    shadowNormalOffset = 1.5f * 2.f * radius / static_cast<float>(r.options.shadowMapSize);

    // The shadow map's inputs: the light and every caster, the kept (not moving) ones first.
    auto addCaster = [&](std::vector<float>& key, const DrawItem& item) {
      key.insert(key.end(), {static_cast<float>(item.primitive), static_cast<float>(item.mesh)});
      key.insert(key.end(), item.size.data(), item.size.data() + 3);
      key.insert(key.end(), item.position.data(), item.position.data() + 3);
      key.insert(key.end(), item.rotation.coeffs().data(), item.rotation.coeffs().data() + 4);
    };
    std::vector<float> staticKey(lightViewProj.data(), lightViewProj.data() + 16);
    std::vector<float> movingKey;
    staticKey.reserve(16 + 12 * solids.size());
    for (int i : solids) addCaster(scene.items[i].moving ? movingKey : staticKey, scene.items[i]);
    std::vector<float> key = staticKey;
    key.push_back(static_cast<float>(movingKey.size()));  // moving or not is part of it
    key.insert(key.end(), movingKey.begin(), movingKey.end());
    stats_.shadowMapReused = key == r.shadowKey;
    r.shadowKey = std::move(key);
    if (anyMoving && !stats_.shadowMapReused) {
      stats_.staticShadowReused = staticKey == r.staticShadowKey;
      r.staticShadowKey = std::move(staticKey);
    }
  }
  // Depth of the casters with `moving` == moving (all of them when all is set) into fbo.
  auto shadowPass = [&](GLuint fbo, bool clear, bool all, bool moving) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, r.options.shadowMapSize, r.options.shadowMapSize);
    glDepthMask(GL_TRUE);
    if (clear) glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_CULL_FACE);  // open meshes cast shadows too
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.f, 4.f);  // slope-scaled bias against acne
    r.shadowProgram.use();
    r.shadowProgram.set("u_viewProj", lightViewProj);
    for (int i : solids) {
      const DrawItem& item = scene.items[i];
      if (!all && item.moving != moving) continue;
      const ItemTransform t = transformOf(item);
      r.shadowProgram.set("u_model", t.model);
      r.shadowProgram.set("u_scale", t.scale);
      r.shadowProgram.set("u_shift", t.shift);
      r.meshFor(item)->draw();
      ++stats_.drawCalls;
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
  };
  if (shadows && !stats_.shadowMapReused) {
    if (!anyMoving) {
      shadowPass(r.shadowFbo, true, true, false);
      r.movingTexelsValid = false;
    } else {
      // The kept casters' map (drawn again only when they or the light changed), copied, and
      // the moving casters drawn over the copy.
      if (!stats_.staticShadowReused) {
        shadowPass(r.staticShadowFbo, true, false, false);
        ++r.staticShadowVersion;
      }
      const GLint n = r.options.shadowMapSize;
      // The texels the moving casters can cover: their world bounds seen from the light (an
      // orthographic projection), grown by two texels, within the map.
      std::array<int, 4> now{n, n, 0, 0};
      for (int i : solids) {
        if (!scene.items[i].moving) continue;
        DrawList one;
        one.items.push_back(scene.items[i]);
        one.meshes = scene.meshes;
        const Bounds b = one.bounds();
        for (int corner = 0; corner < 8; ++corner) {
          Eigen::Vector3f p;
          for (int k = 0; k < 3; ++k) p[k] = (corner >> k & 1) ? b.max[k] : b.min[k];
          const Eigen::Vector4f c = lightViewProj * p.homogeneous();
          const float tx = (0.5f * c.x() + 0.5f) * static_cast<float>(n);
          const float ty = (0.5f * c.y() + 0.5f) * static_cast<float>(n);
          now[0] = std::min(now[0], static_cast<int>(std::floor(tx)) - 2);
          now[1] = std::min(now[1], static_cast<int>(std::floor(ty)) - 2);
          now[2] = std::max(now[2], static_cast<int>(std::ceil(tx)) + 2);
          now[3] = std::max(now[3], static_cast<int>(std::ceil(ty)) + 2);
        }
      }
      for (int& v : now) v = std::clamp(v, 0, static_cast<int>(n));
      // Back to the kept map where the moving casters were and are: the whole map unless the
      // last frame drew them over this very copy.
      std::array<int, 4> restore{0, 0, n, n};
      if (r.options.partialShadowCopy && r.movingTexelsValid &&
          r.movingTexelsVersion == r.staticShadowVersion) {
        const std::array<int, 4>& was = r.movingTexels;
        restore = {std::min(was[0], now[0]), std::min(was[1], now[1]), std::max(was[2], now[2]),
                   std::max(was[3], now[3])};
      }
      const GLint rw = restore[2] - restore[0], rh = restore[3] - restore[1];
      if (rw > 0 && rh > 0) {
        if (r.copyImage) {
          glCopyImageSubData(r.staticShadowTexture, GL_TEXTURE_2D, 0, restore[0], restore[1], 0,
                             r.shadowTexture, GL_TEXTURE_2D, 0, restore[0], restore[1], 0, rw, rh,
                             1);
        } else {
          glBindFramebuffer(GL_READ_FRAMEBUFFER, r.staticShadowFbo);
          glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r.shadowFbo);
          glBlitFramebuffer(restore[0], restore[1], restore[2], restore[3], restore[0], restore[1],
                            restore[2], restore[3], GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        }
        ++stats_.drawCalls;
      }
      if (now[2] > now[0] && now[3] > now[1]) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(now[0], now[1], now[2] - now[0], now[3] - now[1]);
        shadowPass(r.shadowFbo, false, false, true);
        glDisable(GL_SCISSOR_TEST);
      }
      r.movingTexels = now;
      r.movingTexelsValid = true;
      r.movingTexelsVersion = r.staticShadowVersion;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(targetFbo));
  }

  glViewport(0, 0, width, height);
  const Eigen::Vector3f bg = srgbFromLinear(scene.background);
  glClearColor(bg.x(), bg.y(), bg.z(), 1.f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);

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
    if (item.primitive == Primitive::kMesh)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    r.meshFor(item)->draw();
    ++stats_.drawCalls;
  };
  // The ground, blended into the background, writing no depth (so ghosts below it are still
  // drawn), with the shadow map bound to unit 1.
  auto drawGround = [&] {
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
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
  };

  // The still picture can be blitted into an offscreen target of the Framebuffer's formats.
  bool stillTarget = false;
  if (anyMoving && targetFbo != 0) {
    GLint depthBits = 0, stencilBits = 0, redBits = 0;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, &redBits);
    stillTarget = depthBits == 24 && stencilBits == 0 && redBits == 8;
  }
  if (stillTarget) {
    // Items move (an animation): most of the picture does not change. Everything that does not
    // move is drawn once, lit with the kept casters' shadows, into a still picture that each
    // frame starts from; inside the screen rectangle where the moving items' shadows can fall
    // (their bounds swept along the light to the ground) it is drawn again with every shadow,
    // then the moving items over it. The pixels are those of a full render.
    // `within` (x0, y0, x1, y1 pixels, GL's rows; empty: everything): the items whose screen
    // bounds miss it are not submitted (what the scissor would discard anyway).
    auto drawStill = [&](bool all, std::array<int, 4> within) {
      setFrameUniforms(meshProgram);
      meshProgram.set("u_eye", eye);
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
      glCullFace(GL_BACK);
      const bool cull = within[2] > within[0];
      for (int i : solids) {
        if (!all && scene.items[i].moving) continue;
        if (cull) {
          DrawList one;
          one.items.push_back(scene.items[i]);
          one.meshes = scene.meshes;
          const Bounds b = one.bounds();
          float sx0 = 1e30f, sy0 = 1e30f, sx1 = -1e30f, sy1 = -1e30f;
          bool behind = false;
          for (int corner = 0; corner < 8 && !behind; ++corner) {
            Eigen::Vector3f p;
            for (int k = 0; k < 3; ++k) p[k] = (corner >> k & 1) ? b.max[k] : b.min[k];
            const Eigen::Vector4f c = viewProj * p.homogeneous();
            if (c.w() <= 1e-6f) {
              behind = true;
              break;
            }
            const float px = (0.5f * c.x() / c.w() + 0.5f) * static_cast<float>(width);
            const float py = (0.5f * c.y() / c.w() + 0.5f) * static_cast<float>(height);
            sx0 = std::min(sx0, px), sy0 = std::min(sy0, py);
            sx1 = std::max(sx1, px), sy1 = std::max(sy1, py);
          }
          if (!behind && (sx1 + 2 < within[0] || sx0 - 2 > within[2] || sy1 + 2 < within[1] ||
                          sy0 - 2 > within[3]))
            continue;
        }
        drawItem(scene.items[i], 1.f);
      }
      if (scene.grid) drawGround();
    };
    r.ensureStillCache(width, height);  // binds its colour to unit 1
    glBindTexture(GL_TEXTURE_2D, r.shadowTexture);
    std::vector<float> key(viewProj.data(), viewProj.data() + 16);
    key.insert(key.end(), lightViewProj.data(), lightViewProj.data() + 16);
    key.insert(key.end(),
               {static_cast<float>(width), static_cast<float>(height), bg.x(), bg.y(), bg.z(),
                scene.grid ? scene.gridStep : 0.f, camera.distance, camera.target.x(),
                camera.target.y(), shadows ? 1.f : 0.f, static_cast<float>(r.staticShadowVersion)});
    key.insert(key.end(), receivers.min.data(), receivers.min.data() + 3);
    key.insert(key.end(), receivers.max.data(), receivers.max.data() + 3);
    for (int i : solids) {
      const DrawItem& item = scene.items[i];
      if (item.moving) continue;
      key.insert(key.end(), {static_cast<float>(item.primitive), static_cast<float>(item.mesh),
                             static_cast<float>(item.style)});
      key.insert(key.end(), item.size.data(), item.size.data() + 3);
      key.insert(key.end(), item.position.data(), item.position.data() + 3);
      key.insert(key.end(), item.rotation.coeffs().data(), item.rotation.coeffs().data() + 4);
      key.insert(key.end(), item.colour.data(), item.colour.data() + 4);
    }
    stats_.stillReused = key == r.stillKey;
    if (!stats_.stillReused) {
      glBindFramebuffer(GL_FRAMEBUFFER, r.stillFbo);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glBindTexture(GL_TEXTURE_2D, r.staticShadowTexture);
      drawStill(false, {});
      glBindTexture(GL_TEXTURE_2D, r.shadowTexture);
      r.stillKey = std::move(key);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r.stillFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(targetFbo));
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(targetFbo));
    ++stats_.drawCalls;
    if (shadows) {
      // The moving casters' bounds and their shadow on the ground, grown by the lookups' blur.
      Bounds moving;
      for (int i : solids)
        if (scene.items[i].moving) {
          DrawList one;
          one.items.push_back(scene.items[i]);
          one.meshes = scene.meshes;
          const Bounds b = one.bounds();
          moving.extend(b.min);
          moving.extend(b.max);
        }
      const float grow = 0.02f + 4.f * shadowNormalOffset;
      moving.min -= Eigen::Vector3f::Constant(grow);
      moving.max += Eigen::Vector3f::Constant(grow);
      int x0 = width, y0 = height, x1 = 0, y1 = 0;
      bool behind = false;
      for (int corner = 0; corner < 16 && !behind; ++corner) {
        Eigen::Vector3f p;
        for (int k = 0; k < 3; ++k) p[k] = (corner >> k & 1) ? moving.max[k] : moving.min[k];
        if (corner >= 8 && p.z() > 0.f) p -= (p.z() / toLight.z()) * toLight;  // onto z = 0
        const Eigen::Vector4f c = viewProj * p.homogeneous();
        if (c.w() <= 1e-6f) {
          behind = true;
          break;
        }
        const float px = (0.5f * c.x() / c.w() + 0.5f) * static_cast<float>(width);
        const float py = (0.5f * c.y() / c.w() + 0.5f) * static_cast<float>(height);
        x0 = std::min(x0, static_cast<int>(std::floor(px)) - 2);
        y0 = std::min(y0, static_cast<int>(std::floor(py)) - 2);
        x1 = std::max(x1, static_cast<int>(std::ceil(px)) + 2);
        y1 = std::max(y1, static_cast<int>(std::ceil(py)) + 2);
      }
      if (behind) x0 = y0 = 0, x1 = width, y1 = height;
      x0 = std::clamp(x0, 0, width), x1 = std::clamp(x1, 0, width);
      y0 = std::clamp(y0, 0, height), y1 = std::clamp(y1, 0, height);
      if (x1 > x0 && y1 > y0) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(x0, y0, x1 - x0, y1 - y0);
        glDepthMask(GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        drawStill(false, {x0, y0, x1, y1});
        glDisable(GL_SCISSOR_TEST);
        stats_.stillRedrawnPixels = (x1 - x0) * (y1 - y0);
      }
    }
    // The moving items over it.
    setFrameUniforms(meshProgram);
    meshProgram.set("u_eye", eye);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glCullFace(GL_BACK);
    for (int i : solids)
      if (scene.items[i].moving) drawItem(scene.items[i], 1.f);
    glEnable(GL_BLEND);
  } else {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // Opaque pass.
    setFrameUniforms(meshProgram);
    meshProgram.set("u_eye", eye);
    glCullFace(GL_BACK);
    for (int i : solids) drawItem(scene.items[i], 1.f);
    // Ground: tested against solids.
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    if (scene.grid) drawGround();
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
