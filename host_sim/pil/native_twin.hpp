// The target's controller (same formulation, same configuration path) run natively on the host: the
// reference the PIL trajectory is compared with.
#pragma once

#include <memory>

#include "host_sim/sim/controller.hpp"

namespace rocket::sim::pil {

std::unique_ptr<Controller> make_native_twin();

}  // namespace rocket::sim::pil
