#include "lgp/search/worker_pool.hpp"

#include <cassert>
#include <latch>

#include "lgp/core/thread.hpp"

namespace lgp::search {

WorkerPool::WorkerPool(int threads, int nice) {
  assert(threads >= 1 && threads <= kMaxThreads);
  workers_.reserve(static_cast<size_t>(threads));
  // Every worker is at its niceness when the constructor returns, not whenever it is scheduled.
  std::latch started(threads);
  for (int i = 0; i < threads; ++i)
    workers_.emplace_back([this, nice, &started] {
      setThreadNice(nice);
      started.count_down();
      work();
    });
  started.wait();
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::push(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(job));
  }
  wake_.notify_one();
}

void WorkerPool::work() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing and drained
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    // Jobs are packaged tasks: their exceptions land in their futures. Anything else thrown
    // here (std::bad_alloc of the wrapper) must not escape the thread either.
    try {
      job();
    } catch (...) {
    }
  }
}

int hardwareThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

}  // namespace lgp::search
