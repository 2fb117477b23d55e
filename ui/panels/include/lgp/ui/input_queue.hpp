#pragma once
// Key and mouse-button events between the window system's callbacks and the frames. Dear ImGui
// 1.86 reads key state once per frame (io.KeysDown), so a press and its release within one frame
// (a quick tap, xdotool, a fast typist) leave no trace; two clicks in one frame are one click.
// The window's callbacks queue the events here instead, and each frame takes, in order, the
// events up to the first one for a key or button that already changed in that frame: every
// press is seen for at least one frame, in the order it came, a frame or two late at worst.
// A button event away from where the pointer was in the last frame waits one frame more: ImGui
// first sees the pointer arrive, then the click. (A tab, like every widget that allows
// overlap, takes a click only where the pointer hovered in the frame before; a click that came
// with its move went unseen.)

#include <cmath>
#include <deque>
#include <vector>

namespace lgp::ui {

struct QueuedInput {
  enum class Kind { kKey, kMouseButton };
  Kind kind = Kind::kKey;
  int code = 0;        // GLFW key code, or mouse button (0 left, 1 right, 2 middle)
  bool down = false;   // pressed (true) or released
  int mods = 0;        // GLFW modifier bits at the time
  float x = 0, y = 0;  // cursor position at the time (window pixels), mouse buttons
};

class InputQueue {
 public:
  void push(const QueuedInput& e) { queue_.push_back(e); }
  /// The events of the next frame: in order, up to (not including) the first event for a key or
  /// button that already has an event in this frame. Empty when nothing is queued.
  std::vector<QueuedInput> takeFrame();
  /// The same, where the pointer was at (x, y) in the last frame: the events stop before the
  /// first button event at another position. When that event is the first queued one,
  /// nothing is taken and *moveX, *moveY (when not null) get its position, where the pointer
  /// goes in this frame; *moved says whether they were set.
  std::vector<QueuedInput> takeFrame(float x, float y, bool* moved, float* moveX, float* moveY);
  bool empty() const { return queue_.empty(); }
  int size() const { return static_cast<int>(queue_.size()); }

 private:
  std::vector<QueuedInput> take(bool atPointer, float x, float y, bool* moved, float* moveX,
                                float* moveY);
  std::deque<QueuedInput> queue_;
};

}  // namespace lgp::ui
