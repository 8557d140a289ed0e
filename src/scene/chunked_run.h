// Shared by the scene effects: rays [begin, end) in chunks over threads, each chunk taken by
// the next free thread in increasing order (so a thread's first failures are its lowest
// indices). The first exception stops every worker and is returned; the caller decides
// whether to rethrow it or keep what was judged before.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace wtcheck {

// `work(tid, first, n)` judges rays [first, first + n) on thread `tid` (0 is the caller's).
template <class Work>
std::exception_ptr run_chunks(unsigned threads, std::uint64_t begin, std::uint64_t end, std::uint64_t chunk, Work&& work) {
  std::atomic<std::uint64_t> next{std::min(begin, end)};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&](unsigned tid) {
    try {
      for (;;) {
        const std::uint64_t first = next.fetch_add(chunk);
        if (first >= end) break;
        work(tid, first, std::min(chunk, end - first));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = end;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(1u, threads); ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  return error;
}

}  // namespace wtcheck
