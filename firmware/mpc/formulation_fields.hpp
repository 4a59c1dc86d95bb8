#pragma once
// The runtime fields of one MPC formulation, each named once. A formulation is the mission file's generated
// defaults (gen::FormulationDefaults, vectors as C arrays) or a scenario's [formulation.*] (the host's
// sim::FormulationConfig, Eigen vectors): the same member names, units and sizes. make_ocp_config
// (ocp_config.hpp) and the host's reference scenario (host_sim/scenario/scenario_reference.cpp) copy through
// these visitors. horizon and substeps are compile-time sizes (ocp_dims.hpp), not visited.

#include <type_traits>

namespace rocket::mpc {

// Number of entries of a field: 1 for a bool / number, else the fixed size of a C array or Eigen vector.
template <typename V>
constexpr int formulation_field_size() {
  if constexpr (std::is_arithmetic_v<V>) {
    return 1;
  } else if constexpr (std::is_array_v<V>) {
    return static_cast<int>(std::extent_v<V>);
  } else {
    return static_cast<int>(V::SizeAtCompileTime);
  }
}

// dst = src for one field (a bool / number, or a vector indexable with []), converting the element type.
struct AssignFormulationField {
  template <typename Dst, typename Src>
  void operator()(Dst& dst, const Src& src) const {
    static_assert(formulation_field_size<Dst>() == formulation_field_size<Src>(), "field sizes differ");
    if constexpr (std::is_arithmetic_v<Dst>) {
      dst = static_cast<Dst>(src);
    } else {
      for (int i = 0; i < formulation_field_size<Dst>(); ++i) dst[i] = static_cast<std::decay_t<decltype(dst[i])>>(src[i]);
    }
  }
};

// f(a.m, b.m) for the formulation members that OcpConfig (ocp_config.hpp) holds under the same name and meaning.
template <typename A, typename B, typename F>
void for_each_ocp_config_field(A& a, B& b, F&& f) {
  f(a.interval, b.interval);                      // [s]
  f(a.ground_floor_enabled, b.ground_floor_enabled);
  f(a.ground_floor, b.ground_floor);              // [m]
  f(a.alpha_bound_enabled, b.alpha_bound_enabled);
  f(a.alpha_max, b.alpha_max);                    // [rad]
  f(a.sink_rate_enabled, b.sink_rate_enabled);
  f(a.sink_rate_gain, b.sink_rate_gain);          // [1/s]
  f(a.sink_rate_min, b.sink_rate_min);            // [m/s]
  f(a.glide_slope, b.glide_slope);                // [-]
  f(a.glide_offset, b.glide_offset);              // [m]
  f(a.lateral_speed_gain, b.lateral_speed_gain);  // [1/s]
  f(a.lateral_speed_min, b.lateral_speed_min);    // [m/s]
  f(a.lateral_speed_onset, b.lateral_speed_onset);  // [s]
  f(a.braking_gain, b.braking_gain);              // [1/s]
  f(a.braking_min, b.braking_min);                // [m/s]
  f(a.braking_upper_gain, b.braking_upper_gain);  // [1/s]
  f(a.braking_upper_min, b.braking_upper_min);    // [m/s]
  f(a.braking_soft_l1, b.braking_soft_l1);
  f(a.braking_soft_l2, b.braking_soft_l2);
  f(a.soft_l1, b.soft_l1);
  f(a.soft_l2, b.soft_l2);
  f(a.thrust_floor, b.thrust_floor);              // [N]
  f(a.input_rate_weight, b.input_rate_weight);    // nu
  f(a.fuel_weight, b.fuel_weight);                // [1/(N s)]
}

// f(a.m, b.m) for every runtime member of a formulation: the weights and the height reference (OcpConfig
// holds them under other names; make_ocp_config maps them) and the members above.
template <typename A, typename B, typename F>
void for_each_formulation_field(A& a, B& b, F&& f) {
  f(a.Q, b.Q);          // nx, diagonal
  f(a.R, b.R);          // nu, diagonal
  f(a.Qf, b.Qf);        // nx, diagonal
  f(a.Rf, b.Rf);        // nu, diagonal
  f(a.y_ref, b.y_ref);  // [m]
  for_each_ocp_config_field(a, b, f);
}

// Copies every runtime member of formulation src into formulation dst.
template <typename Dst, typename Src>
void copy_formulation(Dst& dst, const Src& src) {
  for_each_formulation_field(dst, src, AssignFormulationField{});
}

}  // namespace rocket::mpc
