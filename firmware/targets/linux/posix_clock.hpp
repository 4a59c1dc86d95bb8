#pragma once
// CLOCK_MONOTONIC as the controller's clock on a Linux flight computer.

#include <cstdint>
#include <ctime>

#include "firmware/common/clock.hpp"

namespace rocket::targets::linux_board {

inline std::uint64_t monotonic_now_ns(void*) {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

inline MonotonicClock monotonic_clock() { return MonotonicClock{&monotonic_now_ns, nullptr}; }

}  // namespace rocket::targets::linux_board
