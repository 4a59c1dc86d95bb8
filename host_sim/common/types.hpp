// Host-side vector aliases shared by the scenario, plant and simulator.
#pragma once

#include <Eigen/Core>

#include "firmware/model/model_types.hpp"

namespace rocket::sim {

// State [x, y, alpha, vx, vy, alpha_rate]: [m, m, rad, m/s, m/s, rad/s], world frame (x right, y up),
// alpha positive clockwise from vertical; y is the centre-of-mass height above its upright-on-pad height.
using Vec6 = model::State<double>;
// Input [F, theta]: thrust [N], nozzle angle [rad] (positive clockwise, relative to the body axis).
using Vec2 = model::Input<double>;
// Disturbance accelerations [d_x, d_y, d_alpha]: [m/s^2, m/s^2, rad/s^2], world frame.
using Vec3 = model::Disturbance<double>;

inline constexpr int kStateSize = model::kNx;  // 6
inline constexpr int kInputSize = model::kNu;  // 2

}  // namespace rocket::sim
