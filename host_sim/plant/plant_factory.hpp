// Plants by name for the command line and the simulator: "rk4" (Rk4Plant), "chipmunk" (ChipmunkPlant).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "host_sim/plant/plant.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

// Every plant name the command line accepts, available or not: {"rk4", "chipmunk"}.
std::vector<std::string> plant_names();
// The plants this build provides: {"rk4", "chipmunk"}.
std::vector<std::string> available_plants();

// The named plant for the scenario's truth ([plant], simulation.plant_step for rk4, touchdown.upright_time for
// chipmunk) with its [disturbance] forces
// attached, reset to (0, initial.state). Throws NotImplementedError for a reserved name and
// UnknownChoiceError for any other unknown name.
std::unique_ptr<Plant> make_plant(const std::string& name, const Scenario& scenario);

}  // namespace rocket::sim
