// Offscreen rendering through EGL (Mesa llvmpipe): a golden image of every primitive and style,
// and checks of what a user would see (shadows, ghosts, highlight), determinism and GL state.
// Skips with the reason where no headless context can be made.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "lgp/render/render.hpp"
#include "support/image_compare.hpp"

namespace lgp::render {
namespace {

constexpr int kW = 160, kH = 120;

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string why;
    if (!HeadlessContext::available(&why)) {
      skipReason_ = new std::string(why);
      return;
    }
    context_ = new HeadlessContext();
    renderer_ = new Renderer();
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete context_;
    delete skipReason_;
    renderer_ = nullptr;
    context_ = nullptr;
    skipReason_ = nullptr;
  }
  void SetUp() override {
    if (skipReason_) GTEST_SKIP() << *skipReason_;
  }

  Image draw(const DrawList& scene, const Camera& camera, int w = kW, int h = kH) {
    Framebuffer fb(w, h);
    renderer_->render(scene, camera, fb);
    return fb.read();
  }

  static std::string* skipReason_;
  static HeadlessContext* context_;
  static Renderer* renderer_;
};
std::string* RenderTest::skipReason_ = nullptr;
HeadlessContext* RenderTest::context_ = nullptr;
Renderer* RenderTest::renderer_ = nullptr;

DrawItem make(Primitive p, Eigen::Vector3f size, Eigen::Vector3f pos, Eigen::Vector4f colour,
              int id) {
  DrawItem it;
  it.primitive = p;
  it.size = size;
  it.position = pos;
  it.colour = colour;
  it.id = id;
  return it;
}

// A square pyramid, base 0.3 x 0.3 at z = 0, apex at z = 0.35 (counter-clockwise outside).
MeshData pyramid() {
  MeshData m;
  m.vertices = {{-0.15f, -0.15f, 0},
                {0.15f, -0.15f, 0},
                {0.15f, 0.15f, 0},
                {-0.15f, 0.15f, 0},
                {0, 0, 0.35f}};
  m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 2, 1}, {0, 3, 2}};
  return m;
}

// The golden scene: all five primitives, a ghost and a selected item on the ground grid.
DrawList goldenScene(int pyramidMesh) {
  DrawList s;
  s.items.push_back(
      make(Primitive::kBox, {0.3f, 0.3f, 0.3f}, {0.f, -0.45f, 0.15f}, {0.8f, 0.2f, 0.15f, 1.f}, 1));
  DrawItem cyl =
      make(Primitive::kCylinder, {0.12f, 0.4f, 0}, {0.f, 0.f, 0.2f}, {0.2f, 0.6f, 0.25f, 1.f}, 2);
  s.items.push_back(cyl);
  s.items.push_back(
      make(Primitive::kSphere, {0.15f, 0, 0}, {0.f, 0.45f, 0.15f}, {0.2f, 0.35f, 0.85f, 1.f}, 3));
  DrawItem cap =
      make(Primitive::kCapsule, {0.08f, 0.4f, 0}, {0.45f, 0.f, 0.08f}, {0.85f, 0.7f, 0.2f, 1.f}, 4);
  cap.rotation = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitX());
  s.items.push_back(cap);
  DrawItem mesh = make(Primitive::kMesh, {1, 1, 1}, {-0.45f, 0.f, 0.f}, {0.6f, 0.3f, 0.7f, 1.f}, 5);
  mesh.mesh = pyramidMesh;
  s.items.push_back(mesh);
  DrawItem ghost =
      make(Primitive::kBox, {0.25f, 0.25f, 0.25f}, {0.f, 0.f, 0.6f}, {0.3f, 0.8f, 0.9f, 0.4f}, 6);
  ghost.style = Style::kGhost;
  s.items.push_back(ghost);
  s.items.back().rotation = Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ());
  s.items[2].style = Style::kSelected;  // the sphere
  return s;
}

Camera goldenCamera() {
  Camera c;
  c.target = {0.f, 0.f, 0.2f};
  c.distance = 2.2f;
  c.azimuth = -0.6f;
  c.elevation = 0.6f;
  return c;
}

float luminance(const Image& img, int x, int y) {
  const std::uint8_t* p = img.at(x, y);
  return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

// Mean luminance of a (2r+1)^2 block, robust against a grid line through one pixel.
float meanLuminance(const Image& img, int cx, int cy, int r = 2) {
  float sum = 0;
  int n = 0;
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = cx - r; x <= cx + r; ++x)
      if (x >= 0 && y >= 0 && x < img.width && y < img.height) {
        sum += luminance(img, x, y);
        ++n;
      }
  return n ? sum / n : 0.f;
}

class GoldenScene : public RenderTest {
 protected:
  void SetUp() override {
    RenderTest::SetUp();
    if (IsSkipped()) return;
    if (meshId_ < 0) meshId_ = renderer_->addMesh(mesh_);
    scene_ = goldenScene(meshId_);
    scene_.meshes = {&mesh_};
  }
  static inline MeshData mesh_ = pyramid();
  static inline int meshId_ = -1;
  DrawList scene_;
};

TEST_F(GoldenScene, MatchesGolden) {
  const Image img = draw(scene_, goldenCamera());
  EXPECT_EQ(renderer_->lastStats().skippedItems, 0);
  EXPECT_EQ(renderer_->lastStats().ghostItems, 1);
  EXPECT_TRUE(test::matchesGolden(img, "render_primitives.png"));
}

TEST_F(GoldenScene, IsNotBlankAndEveryItemIsWherePickSaysItIs) {
  const Camera cam = goldenCamera();
  const Image img = draw(scene_, cam);
  DrawList empty;
  empty.grid = false;
  const Image background = draw(empty, cam);
  const auto d = test::compareImages(img, background, 8);
  EXPECT_GT(d.differingFraction, 0.3) << "most of the frame shows ground or shapes";
  // The projected centre of each solid item is covered by it: a ray there picks it, and the
  // pixel differs from the empty frame.
  for (const DrawItem& item : scene_.items) {
    if (item.style == Style::kGhost) continue;
    Eigen::Vector3f centre = item.position;
    if (item.primitive == Primitive::kMesh) centre.z() += 0.1f;  // inside the pyramid
    const Eigen::Vector3f px = cam.project(centre, kW, kH);
    const Ray ray = cam.ray(px.x(), px.y(), kW, kH);
    DrawList solids = scene_;
    std::erase_if(solids.items, [](const DrawItem& i) { return i.style == Style::kGhost; });
    const auto hit = pick(solids, ray);
    ASSERT_TRUE(hit) << "item " << item.id;
    EXPECT_EQ(hit->id, item.id);
    const int x = static_cast<int>(px.x()), y = static_cast<int>(px.y());
    const std::uint8_t* a = img.at(x, y);
    const std::uint8_t* b = background.at(x, y);
    EXPECT_GT(std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]), 30)
        << "item " << item.id << " at pixel " << x << "," << y;
  }
}

TEST_F(GoldenScene, GhostIsTranslucentAndSelectedIsHighlighted) {
  const Camera cam = goldenCamera();
  const Image base = draw(scene_, cam);

  // Ghost vs solid: the ghost lets the scene behind show through, so the solid differs.
  DrawList solid = scene_;
  solid.items[5].style = Style::kSolid;
  DrawList without = scene_;
  without.items.erase(without.items.begin() + 5);
  const Image solidImg = draw(solid, cam), withoutImg = draw(without, cam);
  const Eigen::Vector3f g = cam.project(scene_.items[5].position, kW, kH);
  const int gx = static_cast<int>(g.x()), gy = static_cast<int>(g.y());
  auto colourDistance = [&](const Image& a, const Image& b) {
    int sum = 0;
    for (int y = gy - 2; y <= gy + 2; ++y)
      for (int x = gx - 2; x <= gx + 2; ++x)
        for (int c = 0; c < 3; ++c) sum += std::abs(a.at(x, y)[c] - b.at(x, y)[c]);
    return sum / 25.f;  // summed over RGB, per pixel
  };
  EXPECT_GT(test::compareImages(base, solidImg, 8).differingPixels, 50);
  EXPECT_GT(test::compareImages(base, withoutImg, 8).differingPixels, 50);
  // The ghost's pixels differ both from what is behind it and from the opaque version.
  EXPECT_GT(colourDistance(base, withoutImg), 20.f);
  EXPECT_GT(colourDistance(base, solidImg), 20.f);
  std::cout << "ghost vs behind " << colourDistance(base, withoutImg) << ", vs solid "
            << colourDistance(base, solidImg) << "\n";

  // Selected vs solid: the highlight changes the sphere's pixels visibly.
  DrawList plain = scene_;
  plain.items[2].style = Style::kSolid;
  const Image plainImg = draw(plain, cam);
  const Eigen::Vector3f s = cam.project(scene_.items[2].position, kW, kH);
  const std::uint8_t* sel = base.at(static_cast<int>(s.x()), static_cast<int>(s.y()));
  const std::uint8_t* pl = plainImg.at(static_cast<int>(s.x()), static_cast<int>(s.y()));
  EXPECT_GT(sel[0] - pl[0], 20) << "the highlight is warm: red rises";
  EXPECT_GT(test::compareImages(base, plainImg, 8).differingPixels, 100);
}

TEST_F(GoldenScene, RendersAreDeterministicAndBothEntryPointsAgree) {
  const Camera cam = goldenCamera();
  const Image a = draw(scene_, cam);
  const Image b = draw(scene_, cam);
  EXPECT_EQ(a.rgba, b.rgba);
  // render(width, height) into a framebuffer the caller bound: the window code path.
  Framebuffer fb(kW, kH);
  fb.bind();
  renderer_->render(scene_, cam, kW, kH);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_EQ(fb.read().rgba, a.rgba);
  // Resizing gives a frame of the new size with the same content, scaled.
  fb.resize(2 * kW, 2 * kH);
  renderer_->render(scene_, cam, fb);
  const Image big = fb.read();
  EXPECT_EQ(big.width, 2 * kW);
  EXPECT_EQ(big.height, 2 * kH);
}

TEST_F(GoldenScene, ShadowMapIsReusedOnlyWhileCastersAndLightStay) {
  Camera cam = goldenCamera();
  const Image first = draw(scene_, cam);
  draw(scene_, cam);
  EXPECT_TRUE(renderer_->lastStats().shadowMapReused);
  cam.orbit(30, 10);  // the camera is no input of the shadow map
  draw(scene_, cam);
  EXPECT_TRUE(renderer_->lastStats().shadowMapReused);
  // Moving a caster invalidates it; going back must give the original frame, not a stale one.
  DrawList moved = scene_;
  moved.items[0].position.x() += 0.2f;
  const Image movedImg = draw(moved, goldenCamera());
  EXPECT_FALSE(renderer_->lastStats().shadowMapReused);
  EXPECT_GT(test::compareImages(movedImg, first, 8).differingPixels, 50);
  DrawList lit = scene_;
  lit.lightDirection = {0.3f, 0.2f, -1.f};
  draw(lit, goldenCamera());
  EXPECT_FALSE(renderer_->lastStats().shadowMapReused);
  EXPECT_EQ(draw(scene_, goldenCamera()).rgba, first.rgba);
}

TEST_F(GoldenScene, MovingItemsKeepTheOthersShadowMap) {
  // The box moves from frame to frame (an animation): the other casters' shadow map is kept,
  // the box's shadow drawn again over a copy of it, and the picture is the one a fresh shadow
  // map gives.
  const Camera cam = goldenCamera();
  DrawList a = scene_;
  a.items[0].moving = true;
  const Image imgA = draw(a, cam);
  DrawList b = a;
  b.items[0].position.x() += 0.08f;
  const Image imgB = draw(b, cam);
  EXPECT_FALSE(renderer_->lastStats().shadowMapReused);
  EXPECT_TRUE(renderer_->lastStats().staticShadowReused);
  EXPECT_GT(test::compareImages(imgB, imgA, 8).differingPixels, 50);
  DrawList other = b;
  other.items[1].position.y() += 0.01f;  // a kept caster moved: its map is drawn again
  draw(other, cam);
  EXPECT_FALSE(renderer_->lastStats().staticShadowReused);
  EXPECT_EQ(draw(b, cam).rgba, imgB.rgba);
  EXPECT_FALSE(renderer_->lastStats().staticShadowReused);
  draw(b, cam);
  EXPECT_TRUE(renderer_->lastStats().shadowMapReused);
}

TEST_F(GoldenScene, MovingShadowsAreCopiedBackOnlyWhereTheyWere) {
  // Frame after frame the box moves (and once jumps far): only the texels its shadow covered
  // and covers are restored from the kept map and drawn again. Each picture equals, bit for
  // bit, the one of a renderer that copies the whole map (both see the same frames from new).
  const Camera cam = goldenCamera();
  Renderer partial, whole(RendererOptions{1024, false, false});
  Framebuffer a(kW, kH), b(kW, kH);
  DrawList moving = scene_;
  moving.items[0].moving = true;
  int reused = 0;  // frames that kept the map of the others (the partial copy's case)
  for (int f = 0; f < 8; ++f) {
    moving.items[0].position.x() += f == 4 ? 0.3f : 0.05f;
    moving.items[0].position.y() -= 0.02f;
    partial.render(moving, cam, a);
    reused += partial.lastStats().staticShadowReused;
    whole.render(moving, cam, b);
    EXPECT_EQ(a.read().rgba, b.read().rgba) << "frame " << f;
  }
  EXPECT_GE(reused, 4);
}

TEST_F(RenderTest, ShadowDarkensTheGroundUnderAnObject) {
  // A box hovering at z = 0.5 with the light coming down at 45 degrees towards -x: its shadow
  // falls around (-0.5, 0, 0). Seen from straight above, the box hides none of it.
  DrawList s;
  s.items.push_back(
      make(Primitive::kBox, {0.3f, 0.3f, 0.1f}, {0, 0, 0.5f}, {0.8f, 0.8f, 0.8f, 1.f}, 1));
  s.lightDirection = {-1.f, 0.f, -1.f};
  Camera cam;
  cam.target = {0, 0, 0};
  cam.distance = 3.f;
  cam.elevation = 1.55f;
  const Image img = draw(s, cam);
  const Eigen::Vector3f shadow = cam.project({-0.5f, 0, 0}, kW, kH);
  const Eigen::Vector3f lit = cam.project({0.5f, 0, 0}, kW, kH);
  const float shadowL = meanLuminance(img, int(shadow.x()), int(shadow.y()));
  const float litL = meanLuminance(img, int(lit.x()), int(lit.y()));
  EXPECT_LT(shadowL, 0.8f * litL) << "shadow " << shadowL << " vs lit " << litL;
  // Without shadows the same spot is as bright as the lit one.
  s.shadows = false;
  const Image flat = draw(s, cam);
  EXPECT_NEAR(meanLuminance(flat, int(shadow.x()), int(shadow.y())), litL, 0.05f * litL);
}

TEST_F(RenderTest, MovingShadowsFallOnTheStillPicture) {
  // As ShadowDarkensTheGroundUnderAnObject, the box now moving (an animation): the rest of the
  // picture is drawn once and kept; the box's shadow is drawn again where it falls, and is gone
  // where it was.
  DrawList s;
  DrawItem box =
      make(Primitive::kBox, {0.3f, 0.3f, 0.1f}, {0, 0, 0.5f}, {0.8f, 0.8f, 0.8f, 1.f}, 1);
  box.moving = true;
  s.items.push_back(box);
  s.items.push_back(
      make(Primitive::kBox, {0.1f, 0.1f, 0.1f}, {0.6f, 0.6f, 0.05f}, {0.8f, 0.8f, 0.8f, 1.f}, 2));
  // A thin slab where the box's shadow goes: a still item that must receive it.
  s.items.push_back(
      make(Primitive::kBox, {0.5f, 0.5f, 0.02f}, {-0.1f, 0, 0.01f}, {0.8f, 0.8f, 0.8f, 1.f}, 3));
  s.lightDirection = {-1.f, 0.f, -1.f};
  Camera cam;
  cam.target = {0, 0, 0};
  cam.distance = 3.f;
  cam.elevation = 1.55f;
  const Image first = draw(s, cam);
  const Eigen::Vector3f at0 = cam.project({-0.5f, 0, 0}, kW, kH);
  const Eigen::Vector3f lit = cam.project({0.5f, -0.5f, 0}, kW, kH);
  const float litL = meanLuminance(first, int(lit.x()), int(lit.y()));
  EXPECT_LT(meanLuminance(first, int(at0.x()), int(at0.y())), 0.8f * litL);
  s.items[0].position.x() += 0.4f;
  const Image second = draw(s, cam);
  EXPECT_TRUE(renderer_->lastStats().stillReused);
  EXPECT_GT(renderer_->lastStats().stillRedrawnPixels, 0);
  EXPECT_LT(renderer_->lastStats().stillRedrawnPixels, kW * kH / 2);
  // The same frame with nothing moving (every pixel drawn as usual): the box's shadow on the
  // slab where the box now is, none on the ground where it was, in both.
  s.items[0].moving = false;
  const Image still = draw(s, cam);
  const Eigen::Vector3f onSlab = cam.project({-0.1f, 0, 0.02f}, kW, kH);
  const Eigen::Vector3f slabLit = cam.project({-0.1f, 0.2f, 0.02f}, kW, kH);
  const float slabL = meanLuminance(still, int(slabLit.x()), int(slabLit.y()));
  const float shadowL = meanLuminance(still, int(onSlab.x()), int(onSlab.y()));
  EXPECT_LT(shadowL, 0.8f * slabL);
  EXPECT_NEAR(meanLuminance(second, int(onSlab.x()), int(onSlab.y())), shadowL, 0.03f * slabL);
  const float groundL = meanLuminance(still, int(at0.x()), int(at0.y()));
  EXPECT_GT(groundL, 0.8f * litL);
  EXPECT_NEAR(meanLuminance(second, int(at0.x()), int(at0.y())), groundL, 0.03f * groundL)
      << "the old shadow stayed on the ground";
  EXPECT_LT(test::compareImages(second, still, 8).differingFraction, 0.01);
}

TEST_F(RenderTest, GridAndBackgroundAreOptional) {
  DrawList s;
  s.grid = false;
  s.background = {1.f, 0.f, 0.f};
  const Image img = draw(s, Camera());
  for (int y = 0; y < kH; y += 17)
    for (int x = 0; x < kW; x += 13) {
      ASSERT_EQ(img.at(x, y)[0], 255);
      ASSERT_EQ(img.at(x, y)[1], 0);
      ASSERT_EQ(img.at(x, y)[3], 255);
    }
  s.grid = true;
  EXPECT_GT(test::compareImages(draw(s, Camera()), img, 8).differingFraction, 0.2);
}

TEST_F(RenderTest, LinesAreWideFlatAndDepthTestedUnlessOnTop) {
  // A red line across the view at z = 0.2 behind a box (seen from above, the box at z = 0.5
  // covers its middle): visible left and right of the box, hidden behind it; drawn on top, it
  // shows over the box too. The colour is flat: pure red, whatever the light.
  DrawList s;
  s.grid = false;
  s.shadows = false;
  s.background = {0.f, 0.f, 0.f};
  s.items.push_back(
      make(Primitive::kBox, {0.3f, 0.3f, 0.1f}, {0, 0, 0.5f}, {0.8f, 0.8f, 0.8f, 1.f}, 1));
  LineSet l;
  l.points = {{-0.8f, 0, 0.2f}, {0.8f, 0, 0.2f}};
  l.colour = {1.f, 0.f, 0.f, 1.f};
  l.width = 5.f;
  s.lines.push_back(l);
  Camera cam;
  cam.target = {0, 0, 0};
  cam.distance = 3.f;
  cam.elevation = 1.55f;
  const Image img = draw(s, cam);
  const Eigen::Vector3f side = cam.project({-0.5f, 0, 0.2f}, kW, kH);
  const Eigen::Vector3f middle = cam.project({0, 0, 0.2f}, kW, kH);
  const std::uint8_t* p = img.at(int(side.x()), int(side.y()));
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 0);
  // Five pixels wide: red two pixels above and below the centre, not six.
  EXPECT_EQ(img.at(int(side.x()), int(side.y()) - 2)[0], 255);
  EXPECT_EQ(img.at(int(side.x()), int(side.y()) + 6)[0], 0);
  const std::uint8_t* hidden = img.at(int(middle.x()), int(middle.y()));
  EXPECT_GT(hidden[1], 100) << "the box, not the line behind it";
  s.lines[0].onTop = true;
  const Image top = draw(s, cam);
  EXPECT_EQ(top.at(int(middle.x()), int(middle.y()))[0], 255);
  EXPECT_EQ(top.at(int(middle.x()), int(middle.y()))[1], 0);
  // Lines are not part of the bounds that frame a camera.
  EXPECT_FLOAT_EQ(s.bounds().max.x(), 0.15f);
}

TEST_F(RenderTest, UnknownMeshIdsAreSkipped) {
  DrawList s;
  DrawItem m;
  m.primitive = Primitive::kMesh;
  m.mesh = 1000;
  s.items = {m};
  draw(s, Camera());
  EXPECT_EQ(renderer_->lastStats().skippedItems, 1);
  MeshData bad;
  bad.vertices = {{0, 0, 0}};
  bad.triangles = {{0, 1, 2}};
  EXPECT_THROW(renderer_->addMesh(bad), std::invalid_argument);
}

TEST_F(RenderTest, LeavesGlStateAsItFoundIt) {
  Framebuffer fb(kW, kH);
  // Something like ImGui's state: blending on, scissor on, no depth test, VAO 0, program 0.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_SCISSOR_TEST);
  glScissor(1, 2, 3, 4);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glViewport(3, 4, 50, 60);
  glActiveTexture(GL_TEXTURE0);
  while (glGetError() != GL_NO_ERROR) {
  }
  DrawList s = goldenScene(-1);
  s.items.erase(s.items.begin() + 4);  // the mesh item (id -1 here would only be skipped)
  renderer_->render(s, goldenCamera(), fb);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  GLint i = -1;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &i);
  EXPECT_EQ(i, 0);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &i);
  EXPECT_EQ(i, 0);
  glGetIntegerv(GL_CURRENT_PROGRAM, &i);
  EXPECT_EQ(i, 0);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &i);
  EXPECT_EQ(i, GL_TEXTURE0);
  glGetIntegerv(GL_BLEND_SRC_RGB, &i);
  EXPECT_EQ(i, GL_SRC_ALPHA);
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[0], 3);
  EXPECT_EQ(vp[3], 60);
  EXPECT_TRUE(glIsEnabled(GL_BLEND));
  EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_FALSE(glIsEnabled(GL_CULL_FACE));
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace
}  // namespace lgp::render
