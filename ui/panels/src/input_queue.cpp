#include "lgp/ui/input_queue.hpp"

#include <algorithm>

namespace lgp::ui {

std::vector<QueuedInput> InputQueue::takeFrame() {
  std::vector<QueuedInput> frame;
  while (!queue_.empty()) {
    const QueuedInput& e = queue_.front();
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
