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

}  // namespace
}  // namespace lgp::ui
