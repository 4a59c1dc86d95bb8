// The controllers the rocketsim command offers: make_controller(name, scenario).
// Built in: "pd" (baseline, pd_controller.hpp). Reserved until their implementations are registered in
// register_builtin_controllers(): "rti", "sqp", "paper", "ipopt".
#pragma once

#include <memory>
#include <string>

#include "host_sim/sim/controller.hpp"

namespace rocket::sim {

// Adds every built-in controller (and reserves the names not implemented yet) to `registry`.
void register_builtin_controllers(ControllerRegistry& registry);

// The process-wide registry, filled by register_builtin_controllers() on first use.
ControllerRegistry& controller_registry();

// controller_registry().make(name, scenario): throws NotImplementedError / UnknownChoiceError.
std::unique_ptr<Controller> make_controller(const std::string& name, const Scenario& scenario);

}  // namespace rocket::sim
