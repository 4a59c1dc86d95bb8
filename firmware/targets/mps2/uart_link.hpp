#pragma once
// The PIL byte link of the mps2 image: UART 0, timeouts on the free-running timer.

#include <cstddef>
#include <cstdint>

#include "firmware/targets/mps2/cmsdk_timer.hpp"
#include "firmware/targets/mps2/cmsdk_uart.hpp"

namespace rocket::targets::mps2 {

class UartLink {
 public:
  explicit UartLink(FreeRunningClock& clock) : clock_(clock) {}
  void init() { uart_.init(); }
  bool read_byte(std::uint8_t& b, std::uint32_t timeout_ms) {
    return uart_.read(b, clock_, static_cast<std::uint64_t>(timeout_ms) * 25000U);  // 25 000 counts per ms
  }
  void write(const std::uint8_t* data, std::size_t n) { uart_.write(data, n); }

 private:
  FreeRunningClock& clock_;
  Uart0 uart_{};
};

}  // namespace rocket::targets::mps2
