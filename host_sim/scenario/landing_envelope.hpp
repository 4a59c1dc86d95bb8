// The landing envelope of the contract (docs/cli.md, "The landing envelope"): the box of start states the
// controller must land from, by when, and the stretch envelope below it. The one definition read by the
// built-in campaigns (montecarlo), `rocketsim verify` and the tests; scripts read it from
// `rocketsim montecarlo --campaign NAME --print-campaign`.
#pragma once

#include <array>
#include <string>

namespace rocket::sim {

struct StartBox {
  std::array<double, 6> low;   // [m, m, rad, m/s, m/s, rad/s] x, y, alpha, vx, vy, alpha_rate
  std::array<double, 6> high;
};

inline constexpr StartBox kLandingEnvelope = {{0.0, 700.0, -1.05, -20.0, -40.0, -0.2},
                                              {800.0, 1000.0, 1.05, 20.0, 10.0, 0.2}};
inline constexpr double kEnvelopeTouchdownBy = 35.0;  // [s]
// The stretch envelope: the landing envelope with y0 from 300 m up to its floor.
inline constexpr StartBox kStretchEnvelope = {{0.0, 300.0, -1.05, -20.0, -40.0, -0.2},
                                              {800.0, 700.0, 1.05, 20.0, 10.0, 0.2}};

// The box as a campaign file's [initial] table (host_sim/montecarlo/campaign.hpp).
std::string initial_table(const StartBox& box);
// v as a TOML float that reads back as v ("800.0", "-1.05", "0.2").
std::string toml_float(double v);

}  // namespace rocket::sim
