// Closed loop from a spread of start states across the landing envelope of the external contract
// (docs/cli.md, "The landing envelope"): corners, the centre and fixed-seed random points. Every one must
// land inside the default tolerances by 35 s with the RTI controller against the RK4 plant.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "host_sim/controllers/registry.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim {
namespace {

constexpr double kEnvelopeTouchdownBy = 35.0;  // [s]

// Envelope box: [x, y, alpha, vx, vy, alpha_rate] lower and upper bounds (SI).
const std::array<double, 6> kLow = {0.0, 700.0, -1.05, -20.0, -40.0, -0.2};
const std::array<double, 6> kHigh = {800.0, 1000.0, 1.05, 20.0, 10.0, 0.2};

struct Start {
  std::string name;
  Vec6 state;
};

Vec6 make_state(double x, double y, double a, double vx, double vy, double w) {
  Vec6 s;
  s << x, y, a, vx, vy, w;
  return s;
}

// Deterministic on every platform (std:: distributions are not): 64-bit LCG, top 53 bits.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::uint64_t state_;
};

std::vector<Start> envelope_starts() {
  std::vector<Start> v;
  // Corners that combine distance from the pad, tilt and drift away from it, and the centre.
  v.push_back({"corner_left_high_falling", make_state(0, 1000, 1.05, 20, -40, 0.2)});
  v.push_back({"corner_right_high_falling", make_state(800, 1000, -1.05, -20, -40, -0.2)});
  v.push_back({"corner_left_low_rising", make_state(0, 700, -1.05, -20, 10, 0.2)});
  v.push_back({"corner_right_low_rising", make_state(800, 700, 1.05, 20, 10, -0.2)});
  v.push_back({"corner_left_low_falling", make_state(0, 700, 1.05, -20, -40, -0.2)});
  v.push_back({"corner_right_high_rising_away", make_state(800, 1000, 1.05, 20, 10, 0.2)});
  v.push_back({"centre", make_state(400, 850, 0, 0, -15, 0)});
  // Random points, fixed seed.
  Lcg rng(20261213);
  for (int i = 0; i < 5; ++i) {
    Vec6 s;
    for (int j = 0; j < 6; ++j) s[j] = kLow[static_cast<std::size_t>(j)] + rng.uniform() * (kHigh[static_cast<std::size_t>(j)] - kLow[static_cast<std::size_t>(j)]);
    v.push_back({"random_" + std::to_string(i), s});
  }
  return v;
}

// The start random_2 (it first drifts away from the pad, tilted, then descends from ~750 m) perturbed by
// round-off: every component scaled by (1 + e), |e| <= 1e-12. Without the formulation's thrust floor
// the plan coasted at zero thrust there, spinning freely into a fall at ~78 m/s that it could only
// just brake, and which of these starts landed depended on the last bits of the arithmetic: of the
// first 32 perturbations of this sequence, numbers 20 and 26 crashed (vy = -34 and -12 m/s at
// touchdown, Release build) and the other 30 landed. The test flies numbers 20 to 27.
std::vector<Start> roundoff_starts() {
  const Start base = envelope_starts()[9];  // random_2
  std::vector<Start> v;
  Lcg rng(7);
  for (int i = 0; i < 28; ++i) {
    Vec6 s = base.state;
    for (int j = 0; j < 6; ++j) s[j] *= 1.0 + (rng.uniform() - 0.5) * 2e-12;
    if (i >= 20) v.push_back({base.name + "_roundoff_" + std::to_string(i), s});
  }
  return v;
}

class EnvelopeLanding : public ::testing::TestWithParam<Start> {};

TEST_P(EnvelopeLanding, RtiLandsInsideTolerancesBy35s) {
  Scenario s = reference_scenario();
  s.name = GetParam().name;
  s.initial.state = GetParam().state;
  s.touchdown.t_max = kEnvelopeTouchdownBy;
  s.simulation.t_max = kEnvelopeTouchdownBy;
  auto controller = make_controller("rti", s);
  auto plant = make_plant("rk4", s);
  const SimulationResult r = simulate(s, *controller, *plant);
  const SimulationReport& rep = r.report;
  EXPECT_EQ(rep.outcome, Outcome::kLanded) << rep.outcome_detail;
  ASSERT_TRUE(rep.touchdown.has_value());
  EXPECT_LE(std::fabs(rep.touchdown->x - s.target.x), s.touchdown.x_err);
  EXPECT_LE(std::fabs(rep.touchdown->vx), s.touchdown.vx);
  EXPECT_LE(std::fabs(rep.touchdown->vy), s.touchdown.vy);
  EXPECT_LE(std::fabs(rep.touchdown->alpha), s.touchdown.alpha);
  EXPECT_LE(std::fabs(rep.touchdown->alpha_rate), s.touchdown.alpha_rate);
  EXPECT_LE(rep.touchdown->t, kEnvelopeTouchdownBy);
  EXPECT_EQ(rep.nonfinite_commands, 0);
  EXPECT_EQ(rep.command_bounds_violated, 0);
  for (const TickRecord& tick : r.log) EXPECT_GT(tick.lowest_point, -1e-9) << "below ground at t = " << tick.t;
}

INSTANTIATE_TEST_SUITE_P(Envelope, EnvelopeLanding, ::testing::ValuesIn(envelope_starts()),
                         [](const ::testing::TestParamInfo<Start>& start) { return start.param.name; });
INSTANTIATE_TEST_SUITE_P(RoundOff, EnvelopeLanding, ::testing::ValuesIn(roundoff_starts()),
                         [](const ::testing::TestParamInfo<Start>& start) { return start.param.name; });

}  // namespace
}  // namespace rocket::sim
