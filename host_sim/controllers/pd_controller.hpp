// Baseline host-only controller "pd": a cascaded proportional-derivative law, no optimisation, no model
// prediction. It exists so the simulator runs end to end; it is not expected to land inside the tolerances.
//   outer loop: horizontal acceleration from the pad error, vertical acceleration tracking a sink-rate profile
//               vy_ref = -min(sink_gain * y + sink_min, sink_max);
//   thrust vector: F = m |a_des + g e_y| (clamped), direction phi = atan2(a_x, a_y + g) (clamped);
//   inner loop: attitude PD to alpha_des = phi, nozzle from alpha'' = -(r/I) F sin(theta).
#pragma once

#include <string>

#include "host_sim/sim/controller.hpp"

namespace rocket::sim {

struct PdGains {
  double kx = 0.1;            // [1/s^2] horizontal position gain
  double kvx = 0.6;           // [1/s] horizontal velocity gain
  double ax_max = 4.0;        // [m/s^2] horizontal acceleration limit
  double sink_gain = 0.4;     // [1/s] vy_ref slope with height
  double sink_min = 0.4;      // [m/s] vy_ref at y = 0
  double sink_max = 30.0;     // [m/s] largest descent rate
  double kvy = 1.5;           // [1/s] vertical velocity gain
  double tilt_max = 0.6;      // [rad] largest commanded thrust direction from vertical
  double k_alpha = 4.0;       // [1/s^2] attitude gain
  double k_alpha_rate = 4.0;  // [1/s] attitude rate gain
};

class PdController final : public Controller {
 public:
  explicit PdController(const PdGains& gains = PdGains{});
  void reset(const Scenario& scenario) override;
  ControllerOutput step(double t, const Vec6& measurement) override;
  std::string name() const override { return "pd"; }

 private:
  PdGains gains_;
  VehicleConfig vehicle_{};
  double target_x_ = 0.0;
  double arm_ = 0.0;      // [m] nozzle arm r
  double inertia_ = 0.0;  // [kg m^2]
};

}  // namespace rocket::sim
