#pragma once
// The controller configuration of the target images from the PIL Config message (also used by the
// host's native twin of the target, so both configure identically).

#include "firmware/app/controller_settings.hpp"
#include "firmware/comm/messages.hpp"
#include "firmware/targets/common/target_formulation.hpp"

namespace rocket::targets {

// The target formulation with the vehicle, pad and period of a Config message.
template <typename T>
mpc::OcpConfig<T> ocp_from_config(const comm::ConfigMsg& m) {
  mpc::OcpConfig<T> c = target_landing_config<T>();
  c.vehicle.mass = static_cast<T>(m.mass);
  c.vehicle.length = static_cast<T>(m.length);
  c.vehicle.width = static_cast<T>(m.width);
  c.vehicle.gravity = static_cast<T>(m.gravity);
  c.vehicle.thrust_min = static_cast<T>(m.thrust_min);
  c.vehicle.thrust_max = static_cast<T>(m.thrust_max);
  c.vehicle.nozzle_max = static_cast<T>(m.nozzle_max);
  c.state_reference[gen::kX] = static_cast<T>(m.pad_x);
  c.input_reference[gen::kThrust] = c.hover_thrust();
  return c;
}

template <typename T>
app::ControllerSettings<T> settings_from_config(const comm::ConfigMsg& m) {
  return target_controller_settings<T>(static_cast<T>(m.tick));
}

}  // namespace rocket::targets
