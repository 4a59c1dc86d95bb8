// The navigation filter (firmware/nav/navigation_filter.hpp): convergence on a constant disturbance and a
// mass error, consistency of its innovations, rejection of invalid measurements, the sensor delay, the mass as
// a consider state at constant thrust, no heap.
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "firmware/nav/navigation_filter.hpp"
#include "tests/support/alloc_counter.hpp"

namespace rocket::nav {
namespace {

using T = double;
using State = model::State<T>;
using Input = model::Input<T>;
using Filter = NavigationFilter<T>;

constexpr T kTick = 0.02;  // [s]

// The truth: the model with its own mass and disturbance, measured with Gaussian noise.
struct Truth {
  State s;
  model::VehicleParams<T> vehicle = model::reference_vehicle<T>();
  model::Disturbance<T> d = model::Disturbance<T>::Zero();
  std::mt19937_64 rng{42};

  void advance(const Input& u) { s = model::rk4_step<4>(s, u, model::model_parameters(vehicle, d), kTick); }

  State measure(const EstimatorSettings<T>& e) {
    std::normal_distribution<T> n(0.0, 1.0);
    State z = s;
    for (int i = 0; i < 6; ++i) z[i] += e.measurement_std[static_cast<std::size_t>(i)] * n(rng);
    return z;
  }
};

State hover_start() {
  State s;
  s << 400, 500, 0.0, 0, -5, 0;
  return s;
}

// A command that keeps the truth near hover and, with `vary`, moves the thrust enough to tell mass from d_y.
Input command(int k, T hover, bool vary) {
  const T t = static_cast<T>(k) * kTick;
  const T thrust = hover + (vary ? 60.0 * std::sin(1.3 * t) : 0.0);
  return Input(thrust, 0.01 * std::sin(0.7 * t));
}

// A filter told that the disturbance is (nearly) constant converges on it, and on the mass while the thrust
// varies; the accuracy asked is a tenth of the 10 N side load of the wind target (0.033 m/s^2) and 1 % of mass.
TEST(NavigationFilter, ConvergesOnAConstantDisturbanceAndAMassError) {
  EstimatorSettings<T> e;
  e.enabled = true;
  e.disturbance_std = {0.005, 0.005, 0.0005};  // [unit / sqrt(s)]: a constant, up to a slow drift
  e.mass_std = 0.001;                          // [kg / sqrt(s)]
  Filter f;
  f.configure(e, model::reference_vehicle<T>(), kTick);  // the model's mass: 30 kg
  Truth truth;
  truth.s = hover_start();
  truth.vehicle.mass = 33.0;       // 10 % heavier than the model
  truth.d << 0.3, -0.2, 0.02;      // [m/s^2, m/s^2, rad/s^2]
  f.initialize(truth.s);
  for (int k = 0; k < 1500; ++k) {  // 30 s
    ASSERT_EQ(f.correct(truth.measure(e), false), NavUpdate::Accepted) << "tick " << k;
    const Input u = command(k, 33.0 * 9.81, true);
    f.predict(u);
    truth.advance(u);
  }
  // Each estimate within three of the filter's own standard deviations of the truth, and those small.
  const NavEstimate<T>& est = f.estimate();
  const auto& P = f.covariance();
  const T sd[4] = {std::sqrt(P(6, 6)), std::sqrt(P(7, 7)), std::sqrt(P(8, 8)), std::sqrt(P(9, 9))};
  EXPECT_LE(std::fabs(est.disturbance[0] - 0.3), 3.0 * sd[0]);
  EXPECT_LE(std::fabs(est.disturbance[1] + 0.2), 3.0 * sd[1]);
  EXPECT_LE(std::fabs(est.disturbance[2] - 0.02), 3.0 * sd[2]);
  EXPECT_LE(std::fabs(est.mass - 33.0), 3.0 * sd[3]);
  EXPECT_LT(std::fabs(est.disturbance[0] - 0.3), 0.033);   // [m/s^2]
  EXPECT_LT(std::fabs(est.disturbance[1] + 0.2), 0.033);   // [m/s^2]
  EXPECT_LT(std::fabs(est.disturbance[2] - 0.02), 0.0033); // [rad/s^2] the same load at 1 m arm / I
  EXPECT_LT(std::fabs(est.mass - 33.0), 0.33);             // [kg]
  // Position and attitude against the filter's own standard deviation (about 0.03 m and 0.001 rad here): one
  // end-of-run sample, so 5 sigma (a two-sided tail of 6e-7) rather than the 3 above. (It was a flat 0.3 for
  // metres and radians alike: 10 sigma in x and y, 300 sigma in alpha.)
  for (int i = 0; i < 3; ++i) EXPECT_LE(std::fabs(est.state[i] - truth.s[i]), 5.0 * std::sqrt(P(i, i))) << i;
}

TEST(NavigationFilter, AtConstantThrustTheMassIsAConsiderStateAndDyTakesTheError) {
  EstimatorSettings<T> e;
  e.enabled = true;
  Filter f;
  f.configure(e, model::reference_vehicle<T>(), kTick);
  Truth truth;
  truth.s = hover_start();
  truth.vehicle.mass = 33.0;
  f.initialize(truth.s);
  const T thrust = 30.0 * 9.81;  // constant and upright: the truth sinks at F/33 - F/30 = -0.89 m/s^2
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(f.correct(truth.measure(e), false), NavUpdate::Accepted);
    const Input u(thrust, 0.0);
    f.predict(u);
    truth.advance(u);
    ASSERT_FALSE(f.mass_excited()) << "tick " << k;
  }
  // The mass was never updated; the vertical channel carries the whole thrust-to-mass error.
  EXPECT_EQ(f.estimate().mass, 30.0);
  EXPECT_NEAR(f.estimate().disturbance[1], thrust / 33.0 - thrust / 30.0, 3.0 * std::sqrt(f.covariance()(7, 7)));
}

// A truth that is exactly the filter's own stochastic model: process noise on the state and random-walk
// disturbances of the filter's intensities, measurement noise of its R. The innovations must then be
// consistent: the mean NIS inside its two-sided 95 % chi-square interval, about 5 % of the samples above the
// 95 % quantile of chi-square(6).
TEST(NavigationFilter, InnovationStatisticsAreConsistent) {
  EstimatorSettings<T> e;
  e.enabled = true;
  e.estimate_mass = false;
  e.disturbance_std = {0.05, 0.05, 0.01};  // slow enough to stay inside disturbance_max over the run
  e.command_uncertainty = 0.0;              // the truth applies the commands exactly
  Filter f;
  f.configure(e, model::reference_vehicle<T>(), kTick);
  Truth truth;
  truth.s = hover_start();
  f.initialize(truth.s);
  std::normal_distribution<T> n(0.0, 1.0);
  const int ticks = 5000;
  double nis_sum = 0.0;
  int above = 0;
  for (int k = 0; k < ticks; ++k) {
    ASSERT_EQ(f.correct(truth.measure(e), false), NavUpdate::Accepted);
    nis_sum += f.nis();
    above += f.nis() > 12.5916 ? 1 : 0;  // chi-square(6) 95 % quantile
    const Input u = command(k, 30.0 * 9.81 - 30.0 * truth.d[1], false);
    f.predict(u);
    truth.advance(u);
    for (int i = 0; i < 6; ++i) truth.s[i] += e.process_std[static_cast<std::size_t>(i)] * std::sqrt(kTick) * n(truth.rng);
    for (int i = 0; i < 3; ++i) truth.d[i] += e.disturbance_std[static_cast<std::size_t>(i)] * std::sqrt(kTick) * n(truth.rng);
  }
  const double mean = nis_sum / ticks;
  // Two-sided 95 % bounds of the mean of 5000 chi-square(6) samples (Wilson-Hilferty).
  const double k = 6.0 * ticks;
  const double a = 2.0 / (9.0 * k);
  const double lo = k * std::pow(1.0 - a - 1.96 * std::sqrt(a), 3) / ticks;
  const double hi = k * std::pow(1.0 - a + 1.96 * std::sqrt(a), 3) / ticks;
  EXPECT_GE(mean, lo);
  EXPECT_LE(mean, hi);
  const double fraction = static_cast<double>(above) / ticks;
  EXPECT_GT(fraction, 0.03);
  EXPECT_LT(fraction, 0.07);
}

TEST(NavigationFilter, InvalidMeasurementsNeverReachTheState) {
  EstimatorSettings<T> e;
  e.enabled = true;
  Filter f;
  f.configure(e, model::reference_vehicle<T>(), kTick);
  Truth truth;
  truth.s = hover_start();
  f.initialize(truth.s);
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(f.correct(truth.measure(e), false), NavUpdate::Accepted);
    f.predict(command(k, 294.0, false));
    truth.advance(command(k, 294.0, false));
  }
  const Filter::Vector before = f.filter_state();
  const Filter::Matrix p_before = f.covariance();
  for (int i = 0; i < 6; ++i) {
    for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
      State z = truth.measure(e);
      z[i] = bad;
      EXPECT_EQ(f.correct(z, false), NavUpdate::Invalid) << i;
      EXPECT_EQ(f.correct(z, true), NavUpdate::Invalid) << i;  // not even when the gate is off
    }
    State outlier = truth.s;
    outlier[i] += 100.0 * e.measurement_std[static_cast<std::size_t>(i)] + 10.0 * std::sqrt(f.covariance()(i, i));
    EXPECT_EQ(f.correct(outlier, false), NavUpdate::Rejected) << i;
  }
  EXPECT_TRUE(f.filter_state() == before);  // bit for bit
  EXPECT_TRUE(f.covariance() == p_before);
  EXPECT_TRUE(f.estimate().state.allFinite());
}

TEST(NavigationFilter, PositionAttitudeModelEstimatesTheVelocitiesAndIgnoresTheSensorsOnes) {
  EstimatorSettings<T> e;
  e.enabled = true;
  e.measurement = MeasurementModel::PositionAttitude;
  Filter f;
  f.configure(e, model::reference_vehicle<T>(), kTick);
  EXPECT_EQ(f.rows(), 3);
  Truth truth;
  truth.s = hover_start();
  State prior = truth.s;
  prior.tail<3>().setZero();  // velocities unknown at the start
  f.initialize(prior);
  for (int k = 0; k < 500; ++k) {
    State z = truth.measure(e);
    z.tail<3>().setConstant(std::numeric_limits<T>::quiet_NaN());  // a position sensor: no velocities
    ASSERT_EQ(f.correct(z, k == 0), NavUpdate::Accepted) << k;
    f.predict(command(k, 294.0, false));
    truth.advance(command(k, 294.0, false));
  }
  // The velocities (never measured) within three standard deviations, which shrank tenfold from the prior.
  for (int i = 3; i < 6; ++i) {
    const T sd = std::sqrt(f.covariance()(i, i));
    EXPECT_LE(std::fabs(f.estimate().state[i] - truth.s[i]), 3.0 * sd) << i;
    EXPECT_LT(sd, 0.1 * e.initial_std[static_cast<std::size_t>(i)]) << i;
  }
}

// A sensor delay of D ticks: the measurement describes the state D ticks ago. The filter's current estimate
// must track the current truth; a filter that ignores the delay lags by D ticks of motion.
TEST(NavigationFilter, SensorDelayIsCompensated) {
  constexpr int kDelay = 3;
  EstimatorSettings<T> e;
  e.enabled = true;
  e.delay_ticks = kDelay;
  Filter delayed;
  delayed.configure(e, model::reference_vehicle<T>(), kTick);
  EstimatorSettings<T> e0 = e;
  e0.delay_ticks = 0;
  Filter naive;
  naive.configure(e0, model::reference_vehicle<T>(), kTick);
  Truth truth;
  truth.s << 400, 500, 0.1, 8, -20, 0;  // moving fast: the delay matters
  std::array<State, kDelay + 1> past{};
  past.fill(truth.s);
  delayed.initialize(truth.s);
  naive.initialize(truth.s);
  double worst_delayed = 0.0;
  double worst_naive = 0.0;
  for (int k = 0; k < 500; ++k) {
    for (int j = kDelay; j > 0; --j) past[static_cast<std::size_t>(j)] = past[static_cast<std::size_t>(j - 1)];
    past[0] = truth.measure(e);
    const State z = past[kDelay];  // measured kDelay ticks ago
    ASSERT_EQ(delayed.correct(z, false), NavUpdate::Accepted);
    (void)naive.correct(z, true);
    if (k > 100) {
      worst_delayed = std::max(worst_delayed, std::fabs(delayed.estimate().state[1] - truth.s[1]));
      worst_naive = std::max(worst_naive, std::fabs(naive.estimate().state[1] - truth.s[1]));
    }
    const Input u = command(k, 294.0, true);
    delayed.predict(u);
    naive.predict(u);
    truth.advance(u);
  }
  // [m] one measurement standard deviation (measurement_std[1]): the compensated estimate is no worse than a
  // raw measurement of the current height, at any of the 400 ticks. (Its own standard deviation is about
  // 0.03 m, sqrt(P(1, 1)); the bound leaves room for the 3 ticks of prediction without a correction.)
  EXPECT_LT(worst_delayed, 0.5);
  // The naive filter reads a measurement 3 ticks old as current, 1.2 m behind at 20 m/s, and its position
  // gain (P(1, 1) / R ~ 1/300 per tick) pulls its estimate towards that lag over the run. The factor 2 is the
  // requirement: compensating the delay at least halves the worst error.
  EXPECT_GT(worst_naive, 2.0 * worst_delayed);
}

TEST(NavigationFilter, NoHeapAfterInit) {
  EstimatorSettings<T> e;
  e.enabled = true;
  e.delay_ticks = 2;
  static Filter f;
  f.configure(e, model::reference_vehicle<T>(), kTick);
  Truth truth;
  truth.s = hover_start();
  f.initialize(truth.s);
  const long n = rocket::test::allocations_during([&] {
    for (int k = 0; k < 200; ++k) {
      (void)f.correct(truth.measure(e), false);
      f.predict(command(k, 294.0, true));
      truth.advance(command(k, 294.0, true));
    }
  });
  EXPECT_EQ(n, 0);
}

TEST(NavigationFilter, FloatBuildTracksTheDoubleOne) {
  EstimatorSettings<T> e;
  e.enabled = true;
  EstimatorSettings<float> ef;
  ef.enabled = true;
  Filter fd;
  fd.configure(e, model::reference_vehicle<T>(), kTick);
  NavigationFilter<float> ff;
  ff.configure(ef, model::reference_vehicle<float>(), static_cast<float>(kTick));
  Truth truth;
  truth.s = hover_start();
  truth.d << 0.2, 0.1, 0.01;
  fd.initialize(truth.s);
  ff.initialize(truth.s.cast<float>());
  for (int k = 0; k < 1000; ++k) {
    const State z = truth.measure(e);
    ASSERT_EQ(fd.correct(z, false), NavUpdate::Accepted);
    ASSERT_EQ(ff.correct(z.cast<float>(), false), NavUpdate::Accepted);
    const Input u = command(k, 294.0, true);
    fd.predict(u);
    ff.predict(u.cast<float>());
    truth.advance(u);
  }
  // Both filters get the same measurements: they differ by float rounding only, bounded here in the worst
  // case (every rounding of one sign). A tick rounds each state component about ten times at its magnitude
  // (six sequential updates, four RK4 stage sums), <= 10 x ulp / 2, float ulps 3.05e-5 m at x = 400 m and
  // y = 370..500 m, 3.8e-6 m/s at |vx| <= 37 m/s, 9.5e-7 m/s at |vy| <= 10 m/s. The filter forgets such an
  // error at the rate of its gains: the sums over ticks of its response to a unit state error (L1 norms, from
  // a float/double replica of this filter outside the project) are 241 ticks from y to y (~ R / P(1, 1) =
  // 0.25 / 0.03^2), 0.8, 0.5, 58, 19 from x, y, vx, vy to d_x and 1.5, 2.4, 59, 105 to d_y [m/s^2 per m or
  // per m/s]. Worst cases: d_x 1.4e-3 m/s^2 (mostly vx's rounding), d_y 2.2e-3 m/s^2, y 0.037 m, held below
  // with 7 x, 9 x and 1.35 x for what this first-order sum leaves out (the rounding of P and of the gains,
  // small in the replica, whose actual differences are about 5e-5 m/s^2 and 5e-4 m).
  EXPECT_NEAR(ff.estimate().disturbance[0], fd.estimate().disturbance[0], 0.01);
  EXPECT_NEAR(ff.estimate().disturbance[1], fd.estimate().disturbance[1], 0.02);
  EXPECT_NEAR(ff.estimate().state[1], fd.estimate().state[1], 0.05);
}

}  // namespace
}  // namespace rocket::nav
