#pragma once
// CMSDK APB timer 0 of the mps2 boards (0x40000000) as a free-running monotonic clock.
// The timer counts down at the 25 MHz peripheral clock: one count is 40 ns. Under QEMU with
// `-icount shift=0` one instruction takes 1 ns of virtual time, so one count is 40 instructions.

#include <cstdint>

#include "firmware/common/clock.hpp"

namespace rocket::targets::mps2 {

inline constexpr std::uint32_t kTimer0Base = 0x40000000U;
inline constexpr std::uint64_t kTimerNsPerCount = 40U;  // [ns] at 25 MHz

struct CmsdkTimerRegs {
  volatile std::uint32_t ctrl;       // bit 0: enable
  volatile std::uint32_t value;      // current count (down)
  volatile std::uint32_t reload;     // value loaded at zero
  volatile std::uint32_t intstatus;  // write 1: clear
};

inline constexpr std::uint32_t kTimer1Base = 0x40001000U;
inline constexpr unsigned kTimer1Irq = 9U;

inline CmsdkTimerRegs& timer0() { return *reinterpret_cast<CmsdkTimerRegs*>(kTimer0Base); }
inline CmsdkTimerRegs& timer1() { return *reinterpret_cast<CmsdkTimerRegs*>(kTimer1Base); }

// Timer 1 raises its interrupt every `period_counts` counts: a periodic wake-up for WFI waits that
// need a timeout (the interrupt stays masked by PRIMASK, it only ends the WFI).
inline void start_wakeup_ticker(std::uint32_t period_counts) {
  timer1().ctrl = 0U;
  timer1().reload = period_counts;
  timer1().value = period_counts;
  timer1().intstatus = 1U;
  timer1().ctrl = 1U | 8U;  // enable, interrupt enable
}
inline void clear_wakeup_ticker() { timer1().intstatus = 1U; }

// Extends the 32-bit down-counter to 64 bits; call now_ns() more often than every 171 s.
class FreeRunningClock {
 public:
  void start() {
    timer0().ctrl = 0U;
    timer0().reload = 0xFFFFFFFFU;
    timer0().value = 0xFFFFFFFFU;
    timer0().ctrl = 1U;
    last_ = timer0().value;
    counts_ = 0U;
  }
  std::uint64_t counts() {
    const std::uint32_t v = timer0().value;
    counts_ += static_cast<std::uint32_t>(last_ - v);  // down-counter: elapsed = last - now (mod 2^32)
    last_ = v;
    return counts_;
  }
  std::uint64_t now_ns() { return counts() * kTimerNsPerCount; }

  static std::uint64_t now_ns_thunk(void* self) { return static_cast<FreeRunningClock*>(self)->now_ns(); }
  MonotonicClock clock() { return MonotonicClock{&now_ns_thunk, this}; }

 private:
  std::uint32_t last_ = 0U;
  std::uint64_t counts_ = 0U;
};

}  // namespace rocket::targets::mps2
