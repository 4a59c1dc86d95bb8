#include "host_sim/montecarlo/sampler.hpp"

#include <cmath>

#include "host_sim/common/portable_random.hpp"

namespace rocket::sim::mc {
namespace {

constexpr std::int64_t kCorners = std::int64_t{1} << kStateSize;  // 64

void apply(const RunDispersion& d, const Dispersions& spec, Scenario& s) {
  s.plant.mass = d.plant_mass;
  s.plant.length = d.plant_length;
  s.disturbance.thrust_scale = d.thrust_scale;
  s.disturbance.thrust_bias = d.thrust_bias;
  s.disturbance.nozzle_bias = d.nozzle_bias;
  s.disturbance.wind_force = Vec2(d.wind_x, d.wind_y);
  s.disturbance.torque = d.torque;
  s.disturbance.gust_force = Vec2(d.gust_x, d.gust_y);
  s.disturbance.gust_start = d.gust_start;
  s.disturbance.gust_duration = d.gust_duration;
  s.disturbance.noise_std = d.noise_scale * spec.noise_std;
  s.disturbance.delay_ticks = d.delay_ticks;
  s.disturbance.wind_speed = Vec2(d.wind_speed_x, d.wind_speed_y);
  s.disturbance.turbulence_std = d.turbulence_std;
  s.disturbance.sensor_delay_ticks = d.sensor_delay_ticks;
  s.disturbance.thrust_lag = d.thrust_lag;
  s.disturbance.nozzle_lag = d.nozzle_lag;
  s.disturbance.gust_speed = Vec2(d.gust_speed_x, d.gust_speed_y);
}

// The run's dispersions, each range resolved by pick(range) in this fixed order (a random draw uses one value
// of the stream per range, fixed ranges too, so every draw has the same stream position in every campaign);
// pick_ticks(range) resolves the integer delay range.
template <class Pick, class PickTicks>
RunDispersion resolve(const Campaign& c, Pick&& pick, PickTicks&& pick_ticks) {
  const Dispersions& s = c.dispersion;
  RunDispersion d;
  d.plant_mass = pick(s.plant_mass_scale) * c.base.vehicle.mass;
  d.plant_length = pick(s.plant_length_scale) * c.base.vehicle.length;
  d.thrust_scale = pick(s.thrust_scale);
  d.thrust_bias = pick(s.thrust_bias);
  d.nozzle_bias = pick(s.nozzle_bias);
  d.wind_x = pick(s.wind_x);
  d.wind_y = pick(s.wind_y);
  d.torque = pick(s.torque);
  d.gust_x = pick(s.gust_x);
  d.gust_y = pick(s.gust_y);
  d.gust_start = pick(s.gust_start);
  d.gust_duration = pick(s.gust_duration);
  d.noise_scale = pick(s.noise_scale);
  d.delay_ticks = pick_ticks(s.delay_ticks);
  return d;
}

// The dispersions drawn after the run's noise seed, in this fixed order, into d.
template <class Pick, class PickTicks>
void resolve_later(const Campaign& c, Pick&& pick, PickTicks&& pick_ticks, RunDispersion& d) {
  const Dispersions& s = c.dispersion;
  d.wind_speed_x = pick(s.wind_speed_x);
  d.wind_speed_y = pick(s.wind_speed_y);
  d.turbulence_std = pick(s.turbulence_std);
  d.sensor_delay_ticks = pick_ticks(s.sensor_delay_ticks);
  d.thrust_lag = pick(s.thrust_lag);
  d.nozzle_lag = pick(s.nozzle_lag);
  d.gust_speed_x = pick(s.gust_speed_x);
  d.gust_speed_y = pick(s.gust_speed_y);
}

std::int64_t tick_count(double v) { return static_cast<std::int64_t>(std::lround(v)); }

}  // namespace

const char* to_string(StartKind kind) {
  switch (kind) {
    case StartKind::kReference:
      return "reference";
    case StartKind::kCorner:
      return "corner";
    case StartKind::kRandom:
      return "random";
  }
  return "random";
}

RunSpec sample_run(const Campaign& c, std::uint64_t seed, std::int64_t index) {
  Xoshiro256ss rng = Xoshiro256ss::for_run(seed, static_cast<std::uint64_t>(index));
  RunSpec run;
  run.index = index;
  run.scenario = c.base;
  run.scenario.name = c.name + "-" + std::to_string(index);
  // The initial state: 6 draws always (used for random starts only).
  Vec6 drawn;
  for (int i = 0; i < kStateSize; ++i) {
    const Range& r = c.initial.state[static_cast<std::size_t>(i)];
    drawn(i) = r.lo + (r.hi - r.lo) * rng.uniform01();
  }
  std::int64_t k = index;
  if (c.initial.reference && k == 0) {
    run.start = StartKind::kReference;
  } else {
    k -= c.initial.reference ? 1 : 0;
    if (c.initial.corners && k < kCorners) {
      run.start = StartKind::kCorner;
      for (int i = 0; i < kStateSize; ++i) {
        const Range& r = c.initial.state[static_cast<std::size_t>(i)];
        run.scenario.initial.state(i) = ((k >> i) & 1) != 0 ? r.hi : r.lo;
      }
    } else {
      run.start = StartKind::kRandom;
      run.scenario.initial.state = drawn;
    }
  }
  const auto pick = [&rng](const Range& r) { return r.lo + (r.hi - r.lo) * rng.uniform01(); };
  const auto pick_ticks = [&rng](const Range& r) {
    return static_cast<int>(rng.uniform_int(tick_count(r.lo), tick_count(r.hi)));
  };
  run.dispersion = resolve(c, pick, pick_ticks);
  const std::int64_t noise_seed = static_cast<std::int64_t>(rng.next() >> 1U);  // noise stream of this run
  resolve_later(c, pick, pick_ticks, run.dispersion);
  apply(run.dispersion, c.dispersion, run.scenario);
  run.scenario.disturbance.seed = noise_seed;
  return run;
}

Scenario apply_dispersion_extreme(const Campaign& c, bool high) {
  const auto pick = [high](const Range& r) { return high ? r.hi : r.lo; };
  const auto pick_ticks = [&pick](const Range& r) { return static_cast<int>(tick_count(pick(r))); };
  RunDispersion d = resolve(c, pick, pick_ticks);
  resolve_later(c, pick, pick_ticks, d);
  const Dispersions& s = c.dispersion;
  Scenario sc = c.base;
  apply(d, s, sc);
  for (int i = 0; i < kStateSize; ++i) {
    sc.initial.state(i) = pick(c.initial.state[static_cast<std::size_t>(i)]);
  }
  return sc;
}

}  // namespace rocket::sim::mc
