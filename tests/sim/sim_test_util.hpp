// Synthetic controllers for the closed-loop simulator tests.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "host_sim/sim/controller.hpp"

namespace rocket::sim::test {

// Calls `law(tick, t, measurement)` every tick.
class ScriptedController final : public Controller {
 public:
  using Law = std::function<ControllerOutput(int tick, double t, const Vec6& measurement)>;
  explicit ScriptedController(Law law, std::string name = "scripted") : law_(std::move(law)), name_(std::move(name)) {}
  void reset(const Scenario& scenario) override {
    scenario_ = scenario;
    tick_ = 0;
    ++resets;
  }
  ControllerOutput step(double t, const Vec6& measurement) override { return law_(tick_++, t, measurement); }
  std::string name() const override { return name_; }

  int resets = 0;
  Scenario scenario_;

 private:
  Law law_;
  std::string name_;
  int tick_ = 0;
};

inline ControllerOutput command(double thrust, double nozzle, const std::string& status = "solved") {
  ControllerOutput out;
  out.thrust = thrust;
  out.nozzle = nozzle;
  out.status = status;
  return out;
}

}  // namespace rocket::sim::test
