#pragma once
// The board of this build (ROCKET_TARGET_BOARD_MPS2 or ROCKET_TARGET_BOARD_LINUX, set by
// firmware/targets/CMakeLists.txt): start-up, clock and a cost counter for the target-side programs.
//   board_init()       FPU mode, timers
//   board_clock()      MonotonicClock for the controller
//   cost_counter()     [instructions] under QEMU -icount shift=0 on mps2 (40-instruction resolution);
//                      [ns] of CLOCK_MONOTONIC on Linux
//   kCostUnit          name of that unit
//   stack_used()       [bytes] stack high-water mark since board_init() (0 where not measured)

#include <cstdint>

#include "firmware/common/clock.hpp"

#if defined(ROCKET_TARGET_BOARD_MPS2)
#include "firmware/targets/mps2/cmsdk_timer.hpp"
#include "firmware/targets/mps2/cpu.hpp"
#include "firmware/targets/mps2/stack_watermark.hpp"
#elif defined(ROCKET_TARGET_BOARD_LINUX)
#include "firmware/targets/linux/posix_clock.hpp"
#else
#error "define ROCKET_TARGET_BOARD_MPS2 or ROCKET_TARGET_BOARD_LINUX"
#endif

namespace rocket::targets {

#if defined(ROCKET_TARGET_BOARD_MPS2)
inline mps2::FreeRunningClock& board_timer() {
  static mps2::FreeRunningClock clock;
  return clock;
}
inline void board_init() {
  mps2::paint_stack();
  mps2::enable_flush_to_zero();
  mps2::mask_interrupts();
  board_timer().start();
}
inline MonotonicClock board_clock() { return board_timer().clock(); }
inline std::uint64_t cost_counter() { return board_timer().counts() * 40U; }
inline constexpr const char* kCostUnit = "instructions";
inline constexpr const char* kBoardName = "mps2";
inline std::uint32_t stack_used() { return mps2::stack_used_bytes(); }
#else
inline void board_init() {}
inline MonotonicClock board_clock() { return linux_board::monotonic_clock(); }
inline std::uint64_t cost_counter() { return linux_board::monotonic_now_ns(nullptr); }
inline constexpr const char* kCostUnit = "ns";
inline constexpr const char* kBoardName = "linux";
inline std::uint32_t stack_used() { return 0U; }
#endif

}  // namespace rocket::targets
