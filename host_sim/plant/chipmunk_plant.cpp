#include "host_sim/plant/chipmunk_plant.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chipmunk/chipmunk.h>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include "firmware/model/vehicle_params.hpp"
#include "host_sim/common/format.hpp"
#include "host_sim/plant/plant_actuators.hpp"

namespace rocket::sim {
namespace {

constexpr cpCollisionType kBodyType = 1;
constexpr cpCollisionType kGroundType = 2;
constexpr double kGroundHalfLength = 1.0e6;  // [m] the pad extends this far either side of x = 0

// Debian's Chipmunk build prints two lines on stdout whenever a space is made: keep stdout (a command's JSON)
// clean by pointing it at /dev/null meanwhile. One space at a time, so threads do not interleave redirects.
cpSpace* new_space_quietly() {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (saved >= 0 && null_fd >= 0) ::dup2(null_fd, STDOUT_FILENO);
  cpSpace* space = cpSpaceNew();
  std::fflush(stdout);
  if (saved >= 0) {
    ::dup2(saved, STDOUT_FILENO);
    ::close(saved);
  }
  if (null_fd >= 0) ::close(null_fd);
  return space;
}

cpBool on_contact(cpArbiter* /*arb*/, cpSpace* /*space*/, cpDataPointer flag) {
  *static_cast<bool*>(flag) = true;
  return cpTrue;
}

}  // namespace

struct ChipmunkPlant::Space {
  cpSpace* space = nullptr;
  cpBody* body = nullptr;
  cpShape* box = nullptr;
  cpShape* ground = nullptr;
  ~Space() {
    if (ground != nullptr) cpShapeFree(ground);
    if (box != nullptr) cpShapeFree(box);
    if (body != nullptr) cpBodyFree(body);
    if (space != nullptr) cpSpaceFree(space);
  }
};

ChipmunkPlant::ChipmunkPlant(const PlantConfig& truth, double upright_time)
    : truth_(truth), upright_time_(upright_time), space_(std::make_unique<Space>()) {
  if (model::validate<double>(truth) != model::VehicleParamsStatus::kOk) {
    throw std::invalid_argument("ChipmunkPlant: invalid vehicle");
  }
  if (!(truth.width > 0.0)) {
    throw std::invalid_argument("ChipmunkPlant: the body needs a width > 0 (a box, not a rod)");
  }
  if (!valid_fuel_burn(truth)) {
    throw std::invalid_argument("ChipmunkPlant: fuel burn needs isp > 0 and 0 < dry_mass < mass");
  }
  if (!(upright_time >= 0.0) || !std::isfinite(upright_time)) {
    throw std::invalid_argument("ChipmunkPlant: upright_time must be >= 0 (got " + format_double(upright_time) + ")");
  }
  Space& sp = *space_;
  sp.space = new_space_quietly();
  cpSpaceSetGravity(sp.space, cpv(0.0, -truth.gravity));
  cpSpaceSetCollisionSlop(sp.space, 1.0e-4);  // [m] allowed resting overlap (Chipmunk's default is 0.1 m)
  cpSpaceSetIterations(sp.space, kSolverIterations);
  sp.body = cpBodyNew(truth.mass, model::moment_of_inertia<double>(truth));
  sp.box = cpBoxShapeNew(sp.body, truth.width, truth.length, 0.0);
  cpShapeSetFriction(sp.box, 1.0);
  cpShapeSetElasticity(sp.box, kElasticity);
  cpShapeSetCollisionType(sp.box, kBodyType);
  sp.ground = cpSegmentShapeNew(cpSpaceGetStaticBody(sp.space), cpv(-kGroundHalfLength, 0.0),
                                cpv(kGroundHalfLength, 0.0), 0.0);
  cpShapeSetFriction(sp.ground, kGroundFriction);
  cpShapeSetElasticity(sp.ground, kElasticity);
  cpShapeSetCollisionType(sp.ground, kGroundType);
  cpSpaceAddBody(sp.space, sp.body);
  cpSpaceAddShape(sp.space, sp.box);
  cpSpaceAddShape(sp.space, sp.ground);
  cpCollisionHandler* handler = cpSpaceAddCollisionHandler(sp.space, kBodyType, kGroundType);
  handler->beginFunc = &on_contact;
  handler->userData = &contact_;
  reset(0.0, Vec6::Zero());
}

ChipmunkPlant::~ChipmunkPlant() {
  if (space_ && space_->space != nullptr) {
    cpSpaceRemoveShape(space_->space, space_->ground);
    cpSpaceRemoveShape(space_->space, space_->box);
    cpSpaceRemoveBody(space_->space, space_->body);
  }
}

void ChipmunkPlant::set_mass(double m) {
  m_ = m;
  cpBodySetMass(space_->body, m);
  PlantConfig v = truth_;
  v.mass = m;
  cpBodySetMoment(space_->body, model::moment_of_inertia<double>(v));
}

void ChipmunkPlant::reset(double t0, const Vec6& s0) {
  cpBody* b = space_->body;
  set_mass(truth_.mass);
  cpBodySetPosition(b, cpv(s0(gen::kX), s0(gen::kY) + 0.5 * truth_.length));
  cpBodySetAngle(b, -s0(gen::kAlpha));
  cpBodySetVelocity(b, cpv(s0(gen::kVx), s0(gen::kVy)));
  cpBodySetAngularVelocity(b, -s0(gen::kAlphaRate));
  cpBodySetForce(b, cpvzero);
  cpBodySetTorque(b, 0.0);
  cpSpaceReindexShapesForBody(space_->space, b);
  t_ = t0;
  s_ = s0;
  contact_ = false;
  touchdown_.reset();
  clamps_ = ActuatorClampStats{};
  min_height_ = lowest_point_height();
  if (min_height_ <= 0.0) {
    contact_state_ = s0;
    record_touchdown();
  }
}

double ChipmunkPlant::lowest_point_height() const { return model::lowest_point_height(s_, truth_); }

std::optional<double> ChipmunkPlant::fuel_used() const { return fuel_burnt(truth_, m_); }

void ChipmunkPlant::set_disturbance(std::shared_ptr<const DisturbanceSource> disturbance) {
  disturbance_ = std::move(disturbance);
}

Vec6 ChipmunkPlant::body_state() const {
  const cpBody* b = space_->body;
  const cpVect p = cpBodyGetPosition(b);
  const cpVect v = cpBodyGetVelocity(b);
  Vec6 s;
  s << p.x, p.y - 0.5 * truth_.length, -cpBodyGetAngle(b), v.x, v.y, -cpBodyGetAngularVelocity(b);
  return s;
}

bool ChipmunkPlant::step(double thrust, double theta) {
  cpBody* b = space_->body;
  const Vec6 s = body_state();
  const double alpha = s(gen::kAlpha);
  if (thrust > 0.0) {
    const double half = 0.5 * truth_.length;
    const cpVect centre = cpBodyGetPosition(b);
    const cpVect nozzle = cpv(centre.x - half * std::sin(alpha), centre.y - half * std::cos(alpha));
    const cpVect force = cpv(thrust * std::sin(alpha + theta), thrust * std::cos(alpha + theta));
    cpBodyApplyForceAtWorldPoint(b, force, nozzle);
  }
  if (disturbance_) {
    const Wrench w = disturbance_->wrench(t_, s);
    cpBodyApplyForceAtWorldPoint(b, cpv(w.fx, w.fy), cpBodyGetPosition(b));
    cpBodySetTorque(b, cpBodyGetTorque(b) - w.torque);  // ours is clockwise-positive
  }
  contact_state_ = s;  // a contact found in this step is judged at the velocities before its impulse
  cpSpaceStep(space_->space, kStep);
  if (burns_fuel(truth_) && thrust > 0.0) {
    set_mass(std::max(truth_.dry_mass, m_ + mass_rate(truth_, thrust) * kStep));
  }
  return contact_;
}

void ChipmunkPlant::record_touchdown() {
  TouchdownEvent ev;
  ev.t = t_;
  ev.state = contact_state_;
  const Vec6 now = body_state();
  ev.state.head<3>() = now.head<3>();  // position and attitude where the contact was found
  ev.lowest_point = model::lowest_point_height(ev.state, truth_);
  // Engine cut: the body alone on the pad for upright_time.
  const double tip = std::atan2(truth_.width, truth_.length);  // [rad] static tip-over angle
  double max_tilt = std::abs(now(gen::kAlpha));
  const int steps = static_cast<int>(std::ceil(upright_time_ / kStep - 1e-9));
  for (int k = 0; k < steps; ++k) {
    cpSpaceStep(space_->space, kStep);
    max_tilt = std::max(max_tilt, std::abs(-cpBodyGetAngle(space_->body)));
  }
  ev.upright = max_tilt < tip;
  ev.max_tilt_after = max_tilt;
  touchdown_ = ev;
  s_ = ev.state;
  min_height_ = std::min(min_height_, ev.lowest_point);
}

PlantAdvance ChipmunkPlant::advance(const Vec2& command, double duration) {
  if (!command.allFinite()) throw std::invalid_argument("ChipmunkPlant::advance: non-finite command");
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("ChipmunkPlant::advance: duration must be > 0 (got " + format_double(duration) + ")");
  }
  PlantAdvance out;
  out.applied = clamp_to_limits(truth_, command);
  if (touchdown_) {
    out.touched_down = true;
    return out;
  }
  out.clamped = count_clamps(truth_, command, clamps_);

  // Whole Chipmunk steps, the nearest count to duration (time() then says where the plant is: the
  // simulator's next duration makes up any remainder).
  const int steps = std::max(1, static_cast<int>(std::lround(duration / kStep)));
  const double t_begin = t_;
  for (int k = 0; k < steps; ++k) {
    const double thrust = engine_thrust(truth_, out.applied(gen::kThrust), m_);
    const bool touched = step(thrust, out.applied(gen::kNozzle));
    out.impulse += thrust * kStep;
    t_ = t_begin + (k + 1) * kStep;
    if (touched) {
      record_touchdown();
      out.touched_down = true;
      return out;
    }
    s_ = body_state();
    min_height_ = std::min(min_height_, lowest_point_height());
  }
  return out;
}

}  // namespace rocket::sim
