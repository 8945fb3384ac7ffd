#include "manikin/core/interrupt.hpp"

namespace manikin {
namespace {
thread_local InterruptScope* current_scope = nullptr;
}

InterruptScope::InterruptScope(std::function<bool()> poll, double interval)
    : poll_(std::move(poll)),
      interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(interval))),
      last_(std::chrono::steady_clock::now()),
      owner_(std::this_thread::get_id()),
      previous_(current_scope) {
  current_scope = this;
}

InterruptScope::~InterruptScope() { current_scope = previous_; }

InterruptScope* InterruptScope::current() { return current_scope; }

InterruptScope::Adopt::Adopt(InterruptScope* scope) : previous_(current_scope) { current_scope = scope; }
InterruptScope::Adopt::~Adopt() { current_scope = previous_; }

bool InterruptScope::poll() {
  if (stop_.load(std::memory_order_relaxed)) return true;
  if (std::this_thread::get_id() != owner_ || !poll_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < interval_) return false;
  last_ = now;
  if (poll_()) stop_.store(true, std::memory_order_relaxed);
  return stop_.load(std::memory_order_relaxed);
}

}  // namespace manikin
