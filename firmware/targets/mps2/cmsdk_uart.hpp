#pragma once
// CMSDK APB UART 0 of the mps2 boards (0x40004000, RX interrupt = IRQ 0). Receive waits in WFI on the
// RX interrupt with PRIMASK set (no handler, no busy polling, which would starve an emulator).

#include <cstddef>
#include <cstdint>

#include "firmware/targets/mps2/cmsdk_timer.hpp"
#include "firmware/targets/mps2/cpu.hpp"

namespace rocket::targets::mps2 {

inline constexpr std::uint32_t kUart0Base = 0x40004000U;
inline constexpr unsigned kUart0RxIrq = 0U;

struct CmsdkUartRegs {
  volatile std::uint32_t data;       // [7:0] RX / TX byte
  volatile std::uint32_t state;      // bit 0: TX full, bit 1: RX full
  volatile std::uint32_t ctrl;       // bit 0: TX enable, bit 1: RX enable, bit 3: RX interrupt enable
  volatile std::uint32_t intstatus;  // write 1 to clear: bit 0 TX, bit 1 RX
  volatile std::uint32_t bauddiv;    // >= 16
};

class Uart0 {
 public:
  // Also starts the 1 ms wake-up ticker (timer 1) that bounds every WFI wait.
  void init() {
    regs().bauddiv = 16U;
    regs().ctrl = 0x1U | 0x2U | 0x8U;
    nvic_enable(kUart0RxIrq);
    start_wakeup_ticker(25000U);  // 1 ms at 25 MHz
    nvic_enable(kTimer1Irq);
  }

  void write(const std::uint8_t* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      while ((regs().state & 0x1U) != 0U) {
      }
      regs().data = data[i];
    }
  }

  // One byte, or false when `timeout_counts` timer counts (of `clock`) pass first (0: wait forever).
  bool read(std::uint8_t& byte, FreeRunningClock& clock, std::uint64_t timeout_counts) {
    const std::uint64_t t0 = clock.counts();
    for (;;) {
      if ((regs().state & 0x2U) != 0U) {
        byte = static_cast<std::uint8_t>(regs().data & 0xFFU);
        return true;
      }
      if (timeout_counts != 0U && clock.counts() - t0 >= timeout_counts) return false;
      wait_for_interrupt();
      regs().intstatus = 0x2U;
      clear_wakeup_ticker();
      nvic_clear_pending(kUart0RxIrq);
      nvic_clear_pending(kTimer1Irq);
    }
  }

 private:
  static CmsdkUartRegs& regs() { return *reinterpret_cast<CmsdkUartRegs*>(kUart0Base); }
};

}  // namespace rocket::targets::mps2
