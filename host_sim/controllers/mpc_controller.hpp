// Host adapters around the firmware flight controller: "rti", "sqp", "paper" (double) and "rti-f32"
// (single precision). The firmware object is used exactly as on the target; the adapter converts the
// scenario into its runtime configuration and supplies the host's monotonic clock.
#pragma once

#include <memory>

#include "host_sim/sim/controller.hpp"

namespace rocket::sim {

enum class MpcVariant { Rti, Sqp, Paper, RtiFloat };

std::unique_ptr<Controller> make_mpc_controller(MpcVariant variant, const Scenario& scenario);

}  // namespace rocket::sim
