#pragma once
// Injected monotonic clock and a deadline built on it (the math never reads a clock by itself).

#include <cstdint>

namespace rocket {

// [ns] monotonic time source: a function pointer plus its context (no virtual calls, no heap).
struct MonotonicClock {
  std::uint64_t (*now_ns)(void* context) = nullptr;
  void* context = nullptr;
  bool valid() const { return now_ns != nullptr; }
  std::uint64_t now() const { return now_ns != nullptr ? now_ns(context) : 0U; }
};

// A point in time after which iterative work should stop; inactive when the clock is absent.
struct Deadline {
  MonotonicClock clock{};
  std::uint64_t at_ns = 0;  // [ns] absolute, on clock
  bool active = false;
  bool expired() const { return active && clock.valid() && clock.now() >= at_ns; }
};

}  // namespace rocket
