#pragma once
// Navigation filter: an extended Kalman filter over the model's state, augmented with the disturbance
// accelerations d = [d_x, d_y, d_alpha] (random walks) and the mass, for offset-free MPC (docs/estimation.md).
//
//   augmented state  xa = [s (6); d (3); m (1)]          [m, m, rad, m/s, m/s, rad/s | m/s^2, m/s^2, rad/s^2 | kg]
//   prediction       s+ = RK4(s, u, p(m, d), tick), d+ = d, m+ = m - F tick / (isp g0) (isp > 0) or m
//   covariance       P+ = Phi P Phi' + Qd + Bh Su Bh',  Phi = I + F tick + (F tick)^2 / 2,  F = d(sdot, ddot, mdot)/dxa,
//                    Bh = B tick, Su = diag(command_uncertainty * |u - u_prev|)^2 (the applied command's uncertainty)
//   measurement      z = s (full state) or [x, y, alpha]; R diagonal; sequential scalar updates (Joseph form)
//
// A sensor delay of D ticks: the filter's (xa, P) describe the state D ticks ago, where the measurement
// belongs; the current estimate is that mean carried forward through the D commands flown since.
// Fixed size, heap-free, no clocks, no I/O; T = float or double.

#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "firmware/generated/rocket_dims.hpp"
#include "firmware/model/continuous_model.hpp"
#include "firmware/model/model_types.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "firmware/nav/estimator_settings.hpp"

namespace rocket::nav {

template <typename T>
struct NavEstimate {
  model::State<T> state = model::State<T>::Zero();              // at the current tick
  model::Disturbance<T> disturbance = model::Disturbance<T>::Zero();  // [m/s^2, m/s^2, rad/s^2]
  T mass = T(0);                                                // [kg]
};

enum class NavUpdate : std::uint8_t {
  Accepted,  // the measurement corrected the estimate
  Rejected,  // beyond the innovation gate: not used, the filter keeps predicting
  Invalid,   // not finite in a measured row, or the filter is not initialized: not used
};

template <typename T>
class NavigationFilter {
 public:
  static constexpr int kNx = model::kNx;
  static constexpr int kNd = model::kNd;
  static constexpr int kMassIndex = kNx + kNd;
  static constexpr int kNa = kNx + kNd + 1;  // 10 augmented states
  using State = model::State<T>;
  using Input = model::Input<T>;
  using Vector = Eigen::Matrix<T, kNa, 1>;
  using Matrix = Eigen::Matrix<T, kNa, kNa>;

  // Settings are taken as they are (the caller validates them: delay_ticks within kMaxSensorDelayTicks).
  void configure(const EstimatorSettings<T>& settings, const model::VehicleParams<T>& vehicle, T tick) {
    settings_ = settings;
    vehicle_ = vehicle;
    tick_ = tick;
    delay_ = settings.delay_ticks < 0 ? 0
                                      : (settings.delay_ticks > kMaxSensorDelayTicks ? kMaxSensorDelayTicks
                                                                                      : settings.delay_ticks);
    rows_ = settings.measurement == MeasurementModel::FullState ? kNx : 3;
    reset();
  }

  // Uninitialized: the next initialize() (or the first measurement) sets the estimate.
  void reset() {
    initialized_ = false;
    nis_ = T(0);
    thrust_mean_ = vehicle_.mass * vehicle_.gravity;
    thrust_var_ = T(0);
  }

  // Prior: mean `prior` (state), d = 0, the model's mass; covariance from the initial standard deviations
  // (the mass uncorrelated, held until the thrust varies).
  // The commands of the delay window (before the first tick) are taken as hover.
  void initialize(const State& prior) {
    xa_.setZero();
    xa_.template head<kNx>() = prior;
    xa_[kMassIndex] = vehicle_.mass;
    P_.setZero();
    for (int i = 0; i < kNx; ++i) P_(i, i) = sq(settings_.initial_std[static_cast<std::size_t>(i)]);
    if (settings_.estimate_disturbance) {
      for (int i = 0; i < kNd; ++i) P_(kNx + i, kNx + i) = sq(settings_.disturbance_initial_std[static_cast<std::size_t>(i)]);
    }
    if (settings_.estimate_mass) P_(kMassIndex, kMassIndex) = sq(settings_.mass_initial_std);
    Input hover;
    hover << vehicle_.mass * vehicle_.gravity, T(0);
    for (auto& u : history_) u = hover;
    head_ = 0;
    have_flown_ = false;
    initialized_ = true;
    nis_ = T(0);
    update_current();
  }

  bool initialized() const { return initialized_; }

  // Whether the sensor's state component i is a row of the measurement model.
  bool measured(int i) const { return i < rows_; }
  int rows() const { return rows_; }

  // Corrects with z, the sensor's state of delay_ticks ticks ago (only the measured rows are read). With
  // accept_any the innovation gate is not applied (a first fix, or after a long run of rejections).
  NavUpdate correct(const State& z, bool accept_any) {
    nis_ = T(0);
    if (!initialized_) return NavUpdate::Invalid;
    for (int i = 0; i < rows_; ++i) {
      if (!std::isfinite(z[i])) return NavUpdate::Invalid;
    }
    if (!accept_any) {
      const T gate2 = sq(settings_.gate_sigma);
      for (int i = 0; i < rows_; ++i) {
        const T s = P_(i, i) + r(i);
        if (!(sq(z[i] - xa_[i]) <= gate2 * s)) return NavUpdate::Rejected;
      }
    }
    // Sequential scalar updates: with R diagonal their sum of y^2 / S is the batch NIS. A held mass has no
    // correlation with the measured states (freeze_mass), so its gain is zero.
    for (int i = 0; i < rows_; ++i) {
      const Vector pi = P_.col(i);
      const T s = pi[i] + r(i);
      const T y = z[i] - xa_[i];
      nis_ += y * y / s;
      const Vector k = pi / s;
      xa_ += k * y;
      P_.noalias() -= (s * k) * k.transpose();  // P - pi pi' / s
    }
    symmetrize();
    clamp_parameters();
    update_current();
    return NavUpdate::Accepted;
  }

  // The command u [N, rad] was flown for one tick: the filter moves one tick forward.
  void predict(const Input& u) {
    if (!initialized_) return;
    // Thrust excitation: mean and variance over about a second (first-order filters).
    const T a = tick_ < T(1) ? tick_ : T(1);
    const T thrust = std::isfinite(u[gen::kThrust]) ? u[gen::kThrust] : thrust_mean_;
    thrust_mean_ += a * (thrust - thrust_mean_);
    thrust_var_ += a * (sq(thrust - thrust_mean_) - thrust_var_);
    Input flown = u;
    if (delay_ > 0) {  // the filter is delay_ ticks behind: it flies the oldest command of the window
      flown = history_[static_cast<std::size_t>(head_)];
      history_[static_cast<std::size_t>(head_)] = u;
      head_ = (head_ + 1) % delay_;
    }
    const Input change = have_flown_ ? Input(flown - last_flown_) : Input(Input::Zero());
    last_flown_ = flown;
    have_flown_ = true;
    propagate(flown, change);
    update_current();
  }

  const NavEstimate<T>& estimate() const { return current_; }
  const Vector& filter_state() const { return xa_; }  // at the measurement's time (delay_ticks ago)
  const Matrix& covariance() const { return P_; }
  T nis() const { return nis_; }  // normalized innovation squared of the last accepted correction (rows() dof)
  // The thrust varies enough for the mass to be told apart from d_y.
  bool mass_excited() const { return thrust_var_ >= sq(settings_.mass_excitation); }
  const EstimatorSettings<T>& settings() const { return settings_; }

 private:
  static T sq(T v) { return v * v; }
  T r(int i) const { return sq(settings_.measurement_std[static_cast<std::size_t>(i)]); }

  model::ModelParams<T> params_of(const Vector& xa) const {
    model::VehicleParams<T> v = vehicle_;
    v.mass = xa[kMassIndex];
    return model::model_parameters(v, model::Disturbance<T>(xa.template segment<kNd>(kNx)));
  }

  T mass_rate(const Input& u) const {  // [kg/s]
    return settings_.isp > T(0) ? -u[gen::kThrust] / (settings_.isp * static_cast<T>(model::kStandardGravity)) : T(0);
  }

  // change: the command's change from the tick before [N, rad], the standard deviation (times
  // command_uncertainty) of what the actuators really apply.
  void propagate(const Input& u, const Input& change) {
    const State s = xa_.template head<kNx>();
    const model::ModelParams<T> p = params_of(xa_);
    State f;
    model::StateJacobian<T> A;
    model::InputJacobian<T> B;
    model::continuous_jacobians(s, u, p, f, A, B);
    const model::ParameterJacobian<T> Pp = model::continuous_parameter_jacobian(s, u, p);
    const bool mass_free = settings_.estimate_mass && mass_excited();
    Matrix F = Matrix::Zero();
    F.template topLeftCorner<kNx, kNx>() = A;
    F.template block<kNx, kNd>(0, kNx) = Pp.template block<kNx, kNd>(0, gen::kDisturbanceX);
    if (mass_free) F.template block<kNx, 1>(0, kMassIndex) = Pp.col(gen::kMass);
    const Matrix Fh = F * tick_;
    Matrix Phi = Fh * (T(0.5) * Fh);
    Phi += Fh;
    Phi.diagonal().array() += T(1);

    xa_.template head<kNx>() = model::rk4_step<1>(s, u, p, tick_);
    xa_[kMassIndex] += mass_rate(u) * tick_;
    const Matrix PPhi = P_ * Phi.transpose();
    P_.noalias() = Phi * PPhi;
    for (int i = 0; i < kNx; ++i) P_(i, i) += sq(settings_.process_std[static_cast<std::size_t>(i)]) * tick_;
    // The applied command's uncertainty through the input Jacobian over the tick: B_h diag(sigma_u^2) B_h'.
    const model::InputJacobian<T> Bh = B * tick_;
    const model::Input<T> sigma_u = settings_.command_uncertainty * change.cwiseAbs();
    const model::InputJacobian<T> BhS = Bh * sigma_u.cwiseProduct(sigma_u).asDiagonal();
    P_.template topLeftCorner<kNx, kNx>().noalias() += BhS * Bh.transpose();
    if (settings_.estimate_disturbance) {
      for (int i = 0; i < kNd; ++i) P_(kNx + i, kNx + i) += sq(settings_.disturbance_std[static_cast<std::size_t>(i)]) * tick_;
    }
    if (mass_free) P_(kMassIndex, kMassIndex) += sq(settings_.mass_std) * tick_;
    if (!mass_free) freeze_mass();
    symmetrize();
    clamp_parameters();
  }

  // Without thrust excitation the mass is held (a known parameter for now): no correlation with the other
  // states, its variance kept for when the thrust varies again; d_y takes the whole vertical error meanwhile.
  void freeze_mass() {
    const T pmm = P_(kMassIndex, kMassIndex);
    P_.row(kMassIndex).setZero();
    P_.col(kMassIndex).setZero();
    P_(kMassIndex, kMassIndex) = pmm;
  }

  void symmetrize() {
    const Matrix Pt = P_.transpose();
    P_ = T(0.5) * (P_ + Pt);
    for (int i = 0; i < kNa; ++i) {
      if (!(P_(i, i) >= T(0))) P_(i, i) = T(0);
    }
  }

  // The disturbance and mass estimates stay physically plausible whatever the measurements did.
  void clamp_parameters() {
    for (int i = 0; i < kNd; ++i) {
      const T lim = settings_.estimate_disturbance ? settings_.disturbance_max[static_cast<std::size_t>(i)] : T(0);
      T& d = xa_[kNx + i];
      d = d > lim ? lim : (d < -lim ? -lim : d);
    }
    const T lo = vehicle_.mass * (T(1) - settings_.mass_bound);
    const T hi = vehicle_.mass * (T(1) + settings_.mass_bound);
    T& m = xa_[kMassIndex];
    m = m > hi ? hi : (m < lo ? lo : m);
  }

  // The current estimate: the filter's mean carried through the commands of the delay window, oldest first.
  void update_current() {
    State s = xa_.template head<kNx>();
    const model::ModelParams<T> p = params_of(xa_);
    for (int j = 0; j < delay_; ++j) {
      const Input& u = history_[static_cast<std::size_t>((head_ + j) % delay_)];
      s = model::rk4_step<1>(s, u, p, tick_);
    }
    current_.state = s;
    current_.disturbance = xa_.template segment<kNd>(kNx);
    current_.mass = xa_[kMassIndex];
  }

  EstimatorSettings<T> settings_{};
  model::VehicleParams<T> vehicle_ = model::reference_vehicle<T>();
  T tick_ = T(0.02);
  int delay_ = 0;
  int rows_ = kNx;
  bool initialized_ = false;
  Vector xa_ = Vector::Zero();
  Matrix P_ = Matrix::Zero();
  std::array<Input, kMaxSensorDelayTicks> history_{};  // commands flown after the filter's time, oldest at head_
  int head_ = 0;
  NavEstimate<T> current_{};
  T nis_ = T(0);
  Input last_flown_ = Input::Zero();  // [N, rad] the command of the filter's last prediction
  bool have_flown_ = false;
  T thrust_mean_ = T(0);  // [N]
  T thrust_var_ = T(0);   // [N^2]
};

}  // namespace rocket::nav
