// The firmware's navigation-filter settings from a scenario's [estimator], and back (for the defaults).
#pragma once

#include <cstddef>

#include "firmware/nav/estimator_settings.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

template <typename T>
nav::EstimatorSettings<T> estimator_settings_from_scenario(const EstimatorConfig& c) {
  nav::EstimatorSettings<T> s;
  s.enabled = c.enabled;
  s.measurement = c.measure_velocity ? nav::MeasurementModel::FullState : nav::MeasurementModel::PositionAttitude;
  s.delay_ticks = c.delay_ticks;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    s.measurement_std[i] = static_cast<T>(c.measurement_std[k]);
    s.process_std[i] = static_cast<T>(c.process_std[k]);
    s.initial_std[i] = static_cast<T>(c.initial_std[k]);
  }
  s.estimate_disturbance = c.estimate_disturbance;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    s.disturbance_std[i] = static_cast<T>(c.disturbance_std[k]);
    s.disturbance_initial_std[i] = static_cast<T>(c.disturbance_initial_std[k]);
    s.disturbance_max[i] = static_cast<T>(c.disturbance_max[k]);
  }
  s.estimate_mass = c.estimate_mass;
  s.mass_std = static_cast<T>(c.mass_std);
  s.mass_initial_std = static_cast<T>(c.mass_initial_std);
  s.mass_excitation = static_cast<T>(c.mass_excitation);
  s.mass_bound = static_cast<T>(c.mass_bound);
  s.isp = static_cast<T>(c.isp);
  s.command_uncertainty = static_cast<T>(c.command_uncertainty);
  s.gate_sigma = static_cast<T>(c.gate_sigma);
  return s;
}

inline EstimatorConfig estimator_config_from_settings(const nav::EstimatorSettings<double>& s) {
  EstimatorConfig c{};
  c.enabled = s.enabled;
  c.measure_velocity = s.measurement == nav::MeasurementModel::FullState;
  c.delay_ticks = s.delay_ticks;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    c.measurement_std[k] = s.measurement_std[i];
    c.process_std[k] = s.process_std[i];
    c.initial_std[k] = s.initial_std[i];
  }
  c.estimate_disturbance = s.estimate_disturbance;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    c.disturbance_std[k] = s.disturbance_std[i];
    c.disturbance_initial_std[k] = s.disturbance_initial_std[i];
    c.disturbance_max[k] = s.disturbance_max[i];
  }
  c.estimate_mass = s.estimate_mass;
  c.mass_std = s.mass_std;
  c.mass_initial_std = s.mass_initial_std;
  c.mass_excitation = s.mass_excitation;
  c.mass_bound = s.mass_bound;
  c.isp = s.isp;
  c.command_uncertainty = s.command_uncertainty;
  c.gate_sigma = s.gate_sigma;
  return c;
}

}  // namespace rocket::sim
