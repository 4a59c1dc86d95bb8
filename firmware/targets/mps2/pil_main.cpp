// The Cortex-M7 flight image for QEMU mps2-an500: the flight controller behind the framed UART link
// (host_sim's `rocketsim pil` is the other end). picolibc's crt0 provides the vector table, .data/.bss
// set-up and FPU enable; board_init() sets flush-to-zero, masks interrupts (WFI wake-ups only) and
// starts the timers.
#include "firmware/targets/common/pil_loop.hpp"
#include "firmware/targets/common/target_controller.hpp"
#include "firmware/targets/mps2/heap_trap.hpp"
#include "firmware/targets/mps2/uart_link.hpp"

namespace {
using Flight = rocket::app::FlightController<double, rocket::targets::TargetLandingDims>;
Flight g_flight;  // static: the whole solver state, no heap
}  // namespace

int main() {
  using namespace rocket::targets;
  board_init();
  mps2::UartLink link(board_timer());
  link.init();
  PilLoop<double, TargetLandingDims, mps2::UartLink> loop(g_flight, link);
  loop.run();
}
