#pragma once
// A small fixed pool of worker threads that runs level-1 evaluations for the search. Tasks are
// run in submission order by whichever worker is free; results and exceptions come back through
// std::future, so an exception inside a task never escapes its std::thread.

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace lgp::search {

/// The most evaluation threads a search may ask for (search::Options::threads, a scene's
/// `planner.threads`, `--threads`). Each thread holds a level-1 solver's buffers (about 1 MB);
/// no machine this runs on has more cores, so a larger number is a typo (say 1000 for 100) that
/// would only start idle threads.
inline constexpr int kMaxThreads = 256;

class WorkerPool {
 public:
  /// Starts `threads` (1..kMaxThreads) workers at niceness `nice` (core/thread.hpp; 0: unchanged).
  explicit WorkerPool(int threads, int nice = 0);
  /// Finishes the queued tasks, then joins the workers.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()); }

  /// Queues `f()`; the future gives its result or rethrows its exception.
  template <class F>
  auto submit(F f) -> std::future<std::invoke_result_t<F>> {
    using R = std::invoke_result_t<F>;
    auto task = std::make_shared<std::packaged_task<R()>>(std::move(f));
    std::future<R> result = task->get_future();
    push([task] { (*task)(); });
    return result;
  }

 private:
  void push(std::function<void()> job);
  void work();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  bool closing_ = false;
  std::vector<std::thread> workers_;
};

/// std::thread::hardware_concurrency(), at least 1.
int hardwareThreads();

}  // namespace lgp::search
