#include "host_sim/plant/plant_factory.hpp"

#include "host_sim/common/errors.hpp"
#include "host_sim/plant/chipmunk_plant.hpp"
#include "host_sim/plant/disturbance.hpp"
#include "host_sim/plant/rk4_plant.hpp"

namespace rocket::sim {

std::vector<std::string> plant_names() { return {"rk4", "chipmunk"}; }
std::vector<std::string> available_plants() { return {"rk4", "chipmunk"}; }

std::unique_ptr<Plant> make_plant(const std::string& name, const Scenario& scenario) {
  if (name == "rk4") {
    auto plant = std::make_unique<Rk4Plant>(scenario.plant, scenario.simulation.plant_step);
    if (has_forces(scenario.disturbance)) {
      plant->set_disturbance(std::make_shared<ScenarioDisturbance>(scenario.disturbance));
    }
    plant->reset(0.0, scenario.initial.state);
    return plant;
  }
  if (name == "chipmunk") {
    auto plant = std::make_unique<ChipmunkPlant>(scenario.plant, scenario.touchdown.upright_time);
    if (has_forces(scenario.disturbance)) {
      plant->set_disturbance(std::make_shared<ScenarioDisturbance>(scenario.disturbance));
    }
    plant->reset(0.0, scenario.initial.state);
    return plant;
  }
  throw UnknownChoiceError("unknown plant '" + name + "' (choose rk4 or chipmunk)");
}

}  // namespace rocket::sim
