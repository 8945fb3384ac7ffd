#pragma once
/// @file
/// Cooperative interruption of long native calls (Ctrl-C in a terminal or Jupyter).
///
/// A caller that can be interrupted opens an InterruptScope with a poll function (the Python bindings
/// poll PyErr_CheckSignals with the GIL). Long loops call check_interrupt() at safe points: on the thread
/// that opened the scope it runs the poll at most every `interval` seconds; on the worker threads of
/// parallel_for (which carry the scope over) it only reads the scope's flag. Once a poll says stop,
/// check_interrupt() throws manikin::Interrupted on every thread of the call. Without a scope (plain C++
/// use), check_interrupt() costs one thread-local read and never throws.

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "manikin/core/error.hpp"

namespace manikin {

/// Thrown by check_interrupt() once the scope's poll asked to stop (Python: KeyboardInterrupt).
class Interrupted : public Error {
 public:
  Interrupted() : Error("interrupted") {}
};

class InterruptScope {
 public:
  /// `poll` returns true to stop; it is called only on the constructing thread.
  explicit InterruptScope(std::function<bool()> poll, double interval = 0.05);
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  /// The scope of this thread (nullptr: none).
  static InterruptScope* current();
  /// Makes `scope` the current scope of this thread until the returned guard ends (parallel_for's workers).
  class Adopt {
   public:
    explicit Adopt(InterruptScope* scope);
    ~Adopt();
    Adopt(const Adopt&) = delete;
    Adopt& operator=(const Adopt&) = delete;

   private:
    InterruptScope* previous_;
  };

  bool stop_requested() const { return stop_.load(std::memory_order_relaxed); }
  /// Polls (owner thread, rate-limited) and reports whether the call must stop.
  bool poll();

 private:
  std::function<bool()> poll_;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point last_;
  std::thread::id owner_;
  std::atomic<bool> stop_{false};
  InterruptScope* previous_;
};

/// Throws Interrupted when the current scope (if any) asks to stop.
inline void check_interrupt() {
  if (InterruptScope* s = InterruptScope::current())
    if (s->poll()) throw Interrupted();
}

}  // namespace manikin
