#include "lgp/ui/input_queue.hpp"

#include <algorithm>

namespace lgp::ui {

std::vector<QueuedInput> InputQueue::takeFrame() {
  bool moved = false;
  return take(false, 0, 0, &moved, nullptr, nullptr);
}

std::vector<QueuedInput> InputQueue::takeFrame(float x, float y, bool* moved, float* moveX,
                                               float* moveY) {
  bool m = false;
  std::vector<QueuedInput> frame = take(true, x, y, &m, moveX, moveY);
  if (moved) *moved = m;
  return frame;
}

std::vector<QueuedInput> InputQueue::take(bool atPointer, float x, float y, bool* moved,
                                          float* moveX, float* moveY) {
  std::vector<QueuedInput> frame;
  *moved = false;
  while (!queue_.empty()) {
    const QueuedInput& e = queue_.front();
    // Half a pixel: positions come as doubles from the window system, rounded to floats.
    if (atPointer && e.kind == QueuedInput::Kind::kMouseButton &&
        (std::abs(e.x - x) > 0.5f || std::abs(e.y - y) > 0.5f)) {
      if (frame.empty()) {
        *moved = true;
        if (moveX) *moveX = e.x;
        if (moveY) *moveY = e.y;
      }
      break;
    }
    const bool seen = std::any_of(frame.begin(), frame.end(), [&e](const QueuedInput& f) {
      return f.kind == e.kind && f.code == e.code;
    });
    if (seen) break;
    frame.push_back(e);
    queue_.pop_front();
  }
  return frame;
}

}  // namespace lgp::ui
