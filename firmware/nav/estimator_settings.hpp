#pragma once
// Options of the navigation filter (firmware/nav/navigation_filter.hpp): noise model, measurement model,
// which disturbances are estimated, innovation gate. Units per state component [m, m, rad, m/s, m/s, rad/s].

#include <array>
#include <cstdint>

namespace rocket::nav {

// Maximum sensor delay the filter can compensate [ticks] (its input history is sized by it).
inline constexpr int kMaxSensorDelayTicks = 8;

enum class MeasurementModel : std::uint8_t {
  FullState,         // z = s (6 rows)
  PositionAttitude,  // z = [x, y, alpha] (3 rows): the velocities are estimated, the sensor's are ignored
};

constexpr const char* to_string(MeasurementModel m) {
  switch (m) {
    case MeasurementModel::FullState: return "full_state";
    case MeasurementModel::PositionAttitude: return "position_attitude";
  }
  return "unknown";
}

template <typename T>
struct EstimatorSettings {
  bool enabled = false;  // false: the measurement is the state (no filter, no disturbance estimate)
  MeasurementModel measurement = MeasurementModel::FullState;
  int delay_ticks = 0;  // the measurement describes the state this many ticks earlier (0..kMaxSensorDelayTicks)
  // Measurement noise standard deviation per state component (rows of R).
  std::array<T, 6> measurement_std = {T(0.5), T(0.5), T(0.005), T(0.05), T(0.05), T(0.005)};
  // Process noise: white-noise intensity per state component [unit / sqrt(s)] (Q = diag(std^2) dt).
  std::array<T, 6> process_std = {T(0.01), T(0.01), T(0.001), T(0.1), T(0.1), T(0.02)};
  // Initial standard deviation of the state where the first measurement does not set it.
  std::array<T, 6> initial_std = {T(5), T(5), T(0.1), T(5), T(5), T(0.2)};
  // Disturbance accelerations d = [d_x, d_y, d_alpha] [m/s^2, m/s^2, rad/s^2]: estimated iff estimate_disturbance.
  bool estimate_disturbance = true;
  std::array<T, 3> disturbance_std = {T(0.3), T(0.3), T(0.05)};          // random walk [unit / sqrt(s)]
  std::array<T, 3> disturbance_initial_std = {T(0.5), T(0.5), T(0.05)};  // [unit]
  std::array<T, 3> disturbance_max = {T(5), T(5), T(1)};                 // |d_i| bound of the estimate [unit]
  // Mass [kg]: estimated iff estimate_mass, and updated only while the thrust varies by at least
  // mass_excitation [N] (standard deviation over about a second): at constant thrust a mass error and d_y
  // cannot be told apart (docs/estimation.md), so the mass is then a consider state.
  bool estimate_mass = true;
  T mass_std = T(0.02);          // random walk [kg / sqrt(s)]
  T mass_initial_std = T(3);     // [kg]
  T mass_excitation = T(15);     // [N]
  T mass_bound = T(0.5);         // the estimate stays within (1 -+ mass_bound) x the model's mass
  T isp = T(0);                  // [s] > 0: the filter predicts the mass falling by F / (isp g0); 0: constant
  // Uncertainty of the command the actuators really apply, as a fraction of its last change: an actuator delay
  // or lag of about a tick applies the previous command instead (thrust and nozzle; 0: the command is exact).
  T command_uncertainty = T(1);
  // Innovation gate: a measurement whose normalized innovation |z_i - h_i(x)| / sqrt(S_ii) exceeds gate_sigma
  // in any row is rejected (an outlier); the filter keeps predicting.
  T gate_sigma = T(6);
};

}  // namespace rocket::nav
