#include "host_sim/plant/rk4_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "firmware/model/continuous_model.hpp"
#include "host_sim/common/format.hpp"
#include "host_sim/plant/plant_actuators.hpp"

namespace rocket::sim {

namespace {

PlantConfig without_fuel(const VehicleConfig& v) {
  PlantConfig p;
  static_cast<VehicleConfig&>(p) = v;
  return p;
}

}  // namespace

Rk4Plant::Rk4Plant(const PlantConfig& truth, double max_step)
    : truth_(truth),
      params_(model::model_parameters<double>(truth)),
      inertia_per_mass_(model::moment_of_inertia<double>(truth) / truth.mass),
      max_step_(max_step) {
  const model::VehicleParamsStatus status = model::validate<double>(truth);
  if (status != model::VehicleParamsStatus::kOk) {
    throw std::invalid_argument(std::string("Rk4Plant: invalid vehicle (") + model::to_string(status) + ")");
  }
  if (!(max_step > 0.0) || !std::isfinite(max_step)) {
    throw std::invalid_argument("Rk4Plant: max_step must be > 0 (got " + format_double(max_step) + ")");
  }
  if (!valid_fuel_burn(truth)) {
    throw std::invalid_argument("Rk4Plant: fuel burn needs isp > 0 and 0 < dry_mass < mass (got isp " +
                                format_double(truth.isp) + ", dry_mass " + format_double(truth.dry_mass) + ")");
  }
  reset(0.0, Vec6::Zero());
}

Rk4Plant::Rk4Plant(const VehicleConfig& truth, double max_step) : Rk4Plant(without_fuel(truth), max_step) {}

void Rk4Plant::reset(double t0, const Vec6& s0) {
  t_ = t0;
  s_ = s0;
  m_ = truth_.mass;
  touchdown_.reset();
  clamps_ = ActuatorClampStats{};
  min_height_ = contact_height(s0);
  if (min_height_ <= 0.0) {
    record_touchdown(t0, Point{s0, m_});
  }
}

std::optional<double> Rk4Plant::fuel_used() const { return fuel_burnt(truth_, m_); }

double Rk4Plant::lowest_point_height() const { return contact_height(s_); }

void Rk4Plant::set_disturbance(std::shared_ptr<const DisturbanceSource> disturbance) {
  disturbance_ = std::move(disturbance);
}

double Rk4Plant::contact_height(const Vec6& s) const { return model::lowest_point_height(s, truth_); }

Vec2 Rk4Plant::clamp(const Vec2& command) const { return clamp_to_limits(truth_, command); }

double Rk4Plant::engine_thrust(double F, double m) const { return sim::engine_thrust(truth_, F, m); }

Rk4Plant::Point Rk4Plant::derivative(double t, const Point& p, const Vec2& u) const {
  model::ModelParams<double> params = params_;
  params[gen::kMass] = p.m;
  Vec2 u_engine = u;
  u_engine(gen::kThrust) = engine_thrust(u(gen::kThrust), p.m);
  Point d;
  d.s = model::continuous_dynamics(p.s, u_engine, params);
  d.m = mass_rate(truth_, u_engine(gen::kThrust));
  if (disturbance_) {
    const Wrench w = disturbance_->wrench(t, p.s);
    d.s(gen::kVx) += w.fx / p.m;
    d.s(gen::kVy) += w.fy / p.m;
    d.s(gen::kAlphaRate) += w.torque / (inertia_per_mass_ * p.m);
  }
  return d;
}

Rk4Plant::Point Rk4Plant::rk4_step(double t, const Point& p, const Vec2& u, double h) const {
  const double half = 0.5 * h;
  const auto at = [&p](double c, const Point& k) { return Point{p.s + c * k.s, p.m + c * k.m}; };
  const Point k1 = derivative(t, p, u);
  const Point k2 = derivative(t + half, at(half, k1), u);
  const Point k3 = derivative(t + half, at(half, k2), u);
  const Point k4 = derivative(t + h, at(h, k3), u);
  Point next;
  next.s = p.s + (h / 6.0) * (k1.s + 2.0 * k2.s + 2.0 * k3.s + k4.s);
  next.m = p.m + (h / 6.0) * (k1.m + 2.0 * k2.m + 2.0 * k3.m + k4.m);
  if (burns_fuel(truth_)) {
    next.m = std::max(next.m, truth_.dry_mass);
  }
  return next;
}

PlantAdvance Rk4Plant::advance(const Vec2& command, double duration) {
  if (!command.allFinite()) {
    throw std::invalid_argument("Rk4Plant::advance: non-finite command");
  }
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("Rk4Plant::advance: duration must be > 0 (got " + format_double(duration) + ")");
  }
  PlantAdvance out;
  out.applied = clamp(command);
  if (touchdown_) {
    out.touched_down = true;
    return out;
  }
  out.clamped = count_clamps(truth_, command, clamps_);

  const double ratio = duration / max_step_;
  // Equal steps no longer than max_step (a ratio within 1e-9 of an integer counts as that integer).
  const int steps = std::max(1, static_cast<int>(std::ceil(ratio - 1.0e-9)));
  const double h = duration / steps;
  const double t_begin = t_;
  const double thrust_applied = out.applied(gen::kThrust);
  for (int k = 0; k < steps; ++k) {
    const double t_k = t_begin + k * h;
    const Point from{s_, m_};
    const Point next = rk4_step(t_k, from, out.applied, h);
    const double g1 = contact_height(next.s);
    if (g1 <= 0.0) {
      const double g0 = contact_height(s_);
      const double tau = locate_contact(t_k, from, out.applied, h, g0, g1);
      out.impulse += engine_thrust(thrust_applied, m_) * tau;
      record_touchdown(t_k + tau, rk4_step(t_k, from, out.applied, tau));
      out.touched_down = true;
      return out;
    }
    out.impulse += engine_thrust(thrust_applied, m_) * h;
    min_height_ = std::min(min_height_, g1);
    s_ = next.s;
    m_ = next.m;
    t_ = t_begin + (k + 1) * h;
  }
  t_ = t_begin + duration;
  return out;
}

double Rk4Plant::locate_contact(double t, const Point& p, const Vec2& u, double h, double g0, double g1) const {
  // Bracket [a, b] with g(a) > 0 >= g(b), g(tau) = h_low(rk4_step(t, s, u, tau)).
  double a = 0.0;
  double b = h;
  double ga = g0;
  double gb = g1;
  double best = b;
  double best_g = std::abs(gb);
  int last_replaced = 0;  // +1: a was replaced last, -1: b was replaced last
  for (int iter = 0; iter < 200 && b - a > kContactTimeTolerance; ++iter) {
    double c = (a * gb - b * ga) / (gb - ga);
    if (!(c > a && c < b)) {
      c = 0.5 * (a + b);
    }
    const double gc = contact_height(rk4_step(t, p, u, c).s);
    if (std::abs(gc) < best_g) {
      best = c;
      best_g = std::abs(gc);
    }
    if (gc == 0.0) {
      break;
    }
    if (gc > 0.0) {
      a = c;
      ga = gc;
      if (last_replaced == +1) {
        gb *= 0.5;  // Illinois: b retained twice, halve its weight
      }
      last_replaced = +1;
    } else {
      b = c;
      gb = gc;
      if (last_replaced == -1) {
        ga *= 0.5;
      }
      last_replaced = -1;
    }
  }
  return best;
}

void Rk4Plant::record_touchdown(double t, const Point& p) {
  TouchdownEvent ev;
  ev.t = t;
  ev.state = p.s;
  ev.lowest_point = contact_height(p.s);
  touchdown_ = ev;
  t_ = t;
  s_ = p.s;
  m_ = p.m;
  min_height_ = std::min(min_height_, ev.lowest_point);
}

}  // namespace rocket::sim
