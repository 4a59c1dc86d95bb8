// The aarch64 Linux flight executable: the same flight loop as the mps2 image, frames on stdin/stdout.
// Ends when stdin closes.
#include "firmware/targets/common/pil_loop.hpp"
#include "firmware/targets/common/target_controller.hpp"
#include "firmware/targets/linux/stdio_link.hpp"

namespace {
using Flight = rocket::app::FlightController<double, rocket::targets::TargetLandingDims>;
Flight g_flight;  // static: the whole solver state, no heap
}  // namespace

int main() {
  using namespace rocket::targets;
  board_init();
  linux_board::StdioLink link;
  PilLoop<double, TargetLandingDims, linux_board::StdioLink> loop(g_flight, link);
  while (!link.eof()) loop.poll_once();
  return 0;
}
