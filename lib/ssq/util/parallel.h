#pragma once
// Data parallelism without a task library: a loop over indices shared by a
// few std::threads. Bodies write only their own result slots (or state no
// other index of the same loop touches), so results never depend on the
// scheduling or on the thread count.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ssq::util {

// The thread count a --threads option asks for: `requested` if positive,
// else every core, at most `all_cores_cap`.
inline int thread_count(int requested, int all_cores_cap = 1 << 16) {
  if (requested > 0) return requested;
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, static_cast<unsigned>(all_cores_cap)));
}

// Runs body(i) for i in [0, n) on up to `threads` threads (the calling one
// among them), which take `chunk` consecutive indices at a time. If a body
// throws, no further indices are handed out and, once every thread is done,
// the exception of the lowest index that threw is rethrown.
template <class Body>
void parallel_for(long n, int threads, const Body& body, long chunk = 1) {
  std::atomic<long> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  long failed_index = n;
  auto worker = [&] {
    for (long begin = next.fetch_add(chunk); begin < n; begin = next.fetch_add(chunk))
      for (long i = begin; i < std::min(n, begin + chunk); ++i) try {
          body(i);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(failure_mutex);
          if (i < failed_index) failed_index = i, failure = std::current_exception();
          next = n;
          return;
        }
  };
  std::vector<std::thread> pool;
  for (long t = 1; t < threads && t * chunk < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ssq::util
