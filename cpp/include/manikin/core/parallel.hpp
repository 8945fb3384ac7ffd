#pragma once
/// @file
/// parallel_for: runs fn(i) for i in [0, n) on `threads` threads (the calling thread is one of them),
/// items handed out one at a time; the first exception thrown is rethrown after all threads stop.
/// The caller's InterruptScope (core/interrupt.hpp) is carried to the workers, and every thread checks it
/// between items. A thread the system cannot start ends the call with manikin::Error (after the threads
/// already started have stopped), never with std::terminate.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "manikin/core/check.hpp"
#include "manikin/core/error.hpp"
#include "manikin/core/interrupt.hpp"

namespace manikin {

/// The most threads one call may ask for (a larger request is a mistake, not a speed-up).
constexpr int max_threads = 256;

/// Throws InvalidArgument unless 1 <= threads <= max_threads.
inline void check_threads(long long threads, const char* name = "threads") {
  check_count(threads, 1, max_threads, name);
}

template <typename F>
void parallel_for(std::size_t n, int threads, F&& fn) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  InterruptScope* scope = InterruptScope::current();
  auto keep = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = e;
    failed = true;
  };
  auto work = [&] {
    InterruptScope::Adopt adopt(scope);
    for (std::size_t i = next++; i < n && !failed; i = next++) {
      try {
        check_interrupt();
        fn(i);
      } catch (...) {
        keep(std::current_exception());
      }
    }
  };
  const std::size_t count = std::min<std::size_t>(
      static_cast<std::size_t>(std::clamp(threads, 1, max_threads)), std::max<std::size_t>(n, 1));
  std::vector<std::thread> pool;
  pool.reserve(count);
  for (std::size_t t = 1; t < count && !failed; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::exception& e) {  // std::system_error (EAGAIN), std::bad_alloc
      keep(std::make_exception_ptr(Error("could not start thread " + std::to_string(t + 1) + " of " +
                                         std::to_string(count) + " (" + e.what() +
                                         "): ask for fewer threads")));
    }
  }
  if (!failed) work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace manikin
