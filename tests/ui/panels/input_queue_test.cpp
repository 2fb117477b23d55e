// The window's input queue (input_queue.hpp): a press and its release in one frame reach ImGui
// in two frames, ten quick taps are ten presses, keys and buttons do not hold each other up, and
// the order of events is kept.
#include "lgp/ui/input_queue.hpp"

#include <gtest/gtest.h>

namespace lgp::ui {
namespace {

using K = QueuedInput::Kind;

QueuedInput key(int code, bool down) { return {K::kKey, code, down}; }

TEST(InputQueue, APressAndItsReleaseInOneFrameTakeTwoFrames) {
  InputQueue q;
  q.push(key(83, true));
  q.push(key(83, false));
  std::vector<QueuedInput> f = q.takeFrame();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(f[0].down);
  f = q.takeFrame();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_FALSE(f[0].down);
  EXPECT_TRUE(q.empty());
  EXPECT_TRUE(q.takeFrame().empty());
}

TEST(InputQueue, TenTapsAreTenPresses) {
  InputQueue q;
  for (int i = 0; i < 10; ++i) {
    q.push(key(83, true));
    q.push(key(83, false));
  }
  int presses = 0, frames = 0;
  bool down = false;
  while (!q.empty()) {
    ++frames;
    for (const QueuedInput& e : q.takeFrame()) {
      EXPECT_NE(e.down, down);  // every frame changes the key once
      down = e.down;
      presses += e.down;
    }
  }
  EXPECT_EQ(presses, 10);
  EXPECT_EQ(frames, 20);
}

TEST(InputQueue, ModifiersAndOtherKeysShareAFrame) {
  // Ctrl+Q typed fast: Ctrl and Q go down together; their releases follow in the next frame.
  InputQueue q;
  q.push(key(341, true));
  q.push(key(81, true));
  q.push(key(81, false));
  q.push(key(341, false));
  std::vector<QueuedInput> f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].code, 341);
  EXPECT_EQ(f[1].code, 81);
  EXPECT_TRUE(f[0].down && f[1].down);
  f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_FALSE(f[0].down || f[1].down);
}

TEST(InputQueue, ButtonsAndKeysAreSeparateAndOrderIsKept) {
  // A double click in one frame: press, release, press, release: four frames; a key with the
  // same code as a button is another input.
  InputQueue q;
  for (int i = 0; i < 2; ++i) {
    q.push({K::kMouseButton, 0, true, 0, 10.f + i, 20.f});
    q.push({K::kMouseButton, 0, false, 0, 10.f + i, 20.f});
  }
  q.push(key(0, true));
  std::vector<QueuedInput> f = q.takeFrame();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].x, 10.f);
  EXPECT_EQ(q.takeFrame().size(), 1u);
  EXPECT_EQ(q.takeFrame().size(), 1u);
  f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u);  // the last release and the key
  EXPECT_EQ(f[0].kind, K::kMouseButton);
  EXPECT_EQ(f[0].x, 11.f);
  EXPECT_EQ(f[1].kind, K::kKey);
}

// A click that comes with its pointer move (xdotool "mousemove X Y click 1", a fast hand)
// reaches ImGui in two frames: the move, then the press where the pointer already is. A tab
// takes a click only where the pointer hovered in the frame before.
TEST(InputQueue, AClickAwayFromThePointerWaitsForTheMove) {
  InputQueue q;
  q.push(key(65, true));
  q.push({K::kMouseButton, 0, true, 0, 300.f, 40.f});
  q.push({K::kMouseButton, 0, false, 0, 300.f, 40.f});
  bool moved = true;
  float x = 0, y = 0;
  // The key goes at once; the press waits, as it is away from the pointer at (10, 10).
  std::vector<QueuedInput> f = q.takeFrame(10.f, 10.f, &moved, &x, &y);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, K::kKey);
  EXPECT_FALSE(moved);  // a key was taken: the move comes with the next frame
  // Now the press is first: nothing is taken, the pointer moves to it.
  f = q.takeFrame(10.f, 10.f, &moved, &x, &y);
  EXPECT_TRUE(f.empty());
  EXPECT_TRUE(moved);
  EXPECT_EQ(x, 300.f);
  EXPECT_EQ(y, 40.f);
  // With the pointer there, the press and (next frame) the release are taken.
  f = q.takeFrame(300.f, 40.f, &moved, &x, &y);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(f[0].down);
  EXPECT_FALSE(moved);
  f = q.takeFrame(300.f, 40.f, &moved, &x, &y);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_FALSE(f[0].down);
  EXPECT_TRUE(q.empty());
  // A click where the pointer is (within half a pixel) takes one frame.
  q.push({K::kMouseButton, 1, true, 0, 300.3f, 40.f});
  f = q.takeFrame(300.f, 40.f, &moved, &x, &y);
  EXPECT_EQ(f.size(), 1u);
  EXPECT_FALSE(moved);
}

}  // namespace
}  // namespace lgp::ui
