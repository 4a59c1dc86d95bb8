#pragma once
// Messages of the processor-in-the-loop link and their payload encoding (frame.hpp gives the framing).
// Scalars travel as binary64 whatever the controller's scalar type.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/comm/frame.hpp"
#include "firmware/comm/wire.hpp"

namespace rocket::comm {

// host -> target: the controller's model of the vehicle, the pad, the control period.
struct ConfigMsg {
  double tick = 0.02;         // [s] control period
  double pad_x = 0.0;         // [m] pad position
  double mass = 0.0;          // [kg]
  double length = 0.0;        // [m]
  double width = 0.0;         // [m]
  double gravity = 0.0;       // [m/s^2]
  double thrust_min = 0.0;    // [N]
  double thrust_max = 0.0;    // [N]
  double nozzle_max = 0.0;    // [rad]
  std::uint32_t link_timeout_ms = 1000;  // [ms] no measurement for this long: fallback commands
};

// host -> target: the measured state of tick `tick`.
struct MeasurementMsg {
  std::uint32_t tick = 0;
  std::array<double, 6> state{};  // [x, y, alpha, vx, vy, alpha_rate] world frame, SI
};

// host -> target, after Config and before the first measurement: solve the OCP from a cold guess at the
// expected initial state with up to `sqp_iterations` full-SQP iterations (the pre-flight
// initialization), so that the first tick is a warm real-time iteration. Answered by a Telemetry frame
// with tick = kPreflightTick.
struct InitializeMsg {
  std::uint32_t sqp_iterations = 30;
  std::array<double, 6> state{};  // [x, y, alpha, vx, vy, alpha_rate] world frame, SI
};
inline constexpr std::uint32_t kMaxPreflightIterations = 1000;
inline constexpr std::uint32_t kPreflightTick = 0xFFFFFFFFU;  // Telemetry.tick of the pre-flight solve

enum class LinkState : std::uint8_t {
  Ok,        // command computed from this tick's measurement
  Fallback,  // measurements stopped: command from the controller's fallback (previous plan / safe law)
};

// target -> host: the actuator command of tick `tick`.
struct CommandMsg {
  std::uint32_t tick = 0;
  double thrust = 0.0;             // [N]
  double nozzle = 0.0;             // [rad]
  std::uint8_t status = 0;         // app::ControllerStatus
  LinkState link = LinkState::Ok;
};

// target -> host: solver statistics, cost counters and link error counters of tick `tick`.
struct TelemetryMsg {
  std::uint32_t tick = 0;
  std::uint32_t cost_feedback = 0;  // [instructions on mps2 under -icount, else ns] measurement -> command
  std::uint32_t cost_total = 0;     // [same] whole controller step (feedback + preparation)
  std::uint8_t sqp_status = 0;      // mpc::SqpStatus
  std::uint8_t qp_status = 0;       // qp::QpStatus
  std::uint8_t measurement = 0;     // app::MeasurementStatus
  std::uint16_t qp_iterations = 0;
  std::uint16_t sqp_iterations = 0;
  std::uint16_t consecutive_failures = 0;
  double kkt = 0.0;
  double cost = 0.0;
  std::uint32_t frames_ok = 0;      // frames accepted by the target
  std::uint16_t bad_crc = 0;        // frames rejected by the target, by reason (saturating)
  std::uint16_t bad_length = 0;
  std::uint16_t bad_type = 0;
  std::uint16_t bad_sequence = 0;
  std::uint16_t truncated = 0;
  std::uint32_t stack_used = 0;     // [bytes] stack high-water mark (0: not measured)
};

inline std::uint16_t saturate16(std::uint32_t v) { return v > 0xFFFFU ? std::uint16_t{0xFFFF} : static_cast<std::uint16_t>(v); }

// Payload encoders: return the payload size (0 on overflow). Decoders: false when the payload size
// does not match or a field is invalid (the message is then not acted on).
inline std::size_t encode(const ConfigMsg& m, std::uint8_t* buf, std::size_t cap) {
  WireWriter w(buf, cap);
  w.f64(m.tick); w.f64(m.pad_x); w.f64(m.mass); w.f64(m.length); w.f64(m.width); w.f64(m.gravity);
  w.f64(m.thrust_min); w.f64(m.thrust_max); w.f64(m.nozzle_max); w.u32(m.link_timeout_ms);
  return w.ok() ? w.size() : 0;
}
inline bool decode(const std::uint8_t* buf, std::size_t n, ConfigMsg& m) {
  if (n != payload_size(static_cast<std::uint8_t>(MessageType::Config))) return false;
  WireReader r(buf, n);
  m.tick = r.f64(); m.pad_x = r.f64(); m.mass = r.f64(); m.length = r.f64(); m.width = r.f64();
  m.gravity = r.f64(); m.thrust_min = r.f64(); m.thrust_max = r.f64(); m.nozzle_max = r.f64();
  m.link_timeout_ms = r.u32();
  const bool positive = m.tick > 0.0 && m.mass > 0.0 && m.length > 0.0 && m.width >= 0.0 && m.gravity > 0.0 &&
                        m.thrust_max > m.thrust_min && m.thrust_min >= 0.0 && m.nozzle_max > 0.0;
  return r.ok() && r.at_end() && positive && m.pad_x == m.pad_x;
}

inline std::size_t encode(const MeasurementMsg& m, std::uint8_t* buf, std::size_t cap) {
  WireWriter w(buf, cap);
  w.u32(m.tick);
  for (double v : m.state) w.f64(v);
  return w.ok() ? w.size() : 0;
}
inline bool decode(const std::uint8_t* buf, std::size_t n, MeasurementMsg& m) {
  if (n != payload_size(static_cast<std::uint8_t>(MessageType::Measurement))) return false;
  WireReader r(buf, n);
  m.tick = r.u32();
  for (double& v : m.state) v = r.f64();  // non-finite values are the controller's to reject
  return r.ok() && r.at_end();
}

inline std::size_t encode(const InitializeMsg& m, std::uint8_t* buf, std::size_t cap) {
  WireWriter w(buf, cap);
  w.u32(m.sqp_iterations);
  for (double v : m.state) w.f64(v);
  return w.ok() ? w.size() : 0;
}
inline bool decode(const std::uint8_t* buf, std::size_t n, InitializeMsg& m) {
  if (n != payload_size(static_cast<std::uint8_t>(MessageType::Initialize))) return false;
  WireReader r(buf, n);
  m.sqp_iterations = r.u32();
  for (double& v : m.state) v = r.f64();  // non-finite values are the controller's to reject
  return r.ok() && r.at_end() && m.sqp_iterations >= 1U && m.sqp_iterations <= kMaxPreflightIterations;
}

inline std::size_t encode(const CommandMsg& m, std::uint8_t* buf, std::size_t cap) {
  WireWriter w(buf, cap);
  w.u32(m.tick); w.f64(m.thrust); w.f64(m.nozzle); w.u8(m.status); w.u8(static_cast<std::uint8_t>(m.link));
  return w.ok() ? w.size() : 0;
}
inline bool decode(const std::uint8_t* buf, std::size_t n, CommandMsg& m) {
  if (n != payload_size(static_cast<std::uint8_t>(MessageType::Command))) return false;
  WireReader r(buf, n);
  m.tick = r.u32(); m.thrust = r.f64(); m.nozzle = r.f64(); m.status = r.u8();
  const std::uint8_t link = r.u8();
  m.link = static_cast<LinkState>(link);
  return r.ok() && r.at_end() && link <= static_cast<std::uint8_t>(LinkState::Fallback);
}

inline std::size_t encode(const TelemetryMsg& m, std::uint8_t* buf, std::size_t cap) {
  WireWriter w(buf, cap);
  w.u32(m.tick); w.u32(m.cost_feedback); w.u32(m.cost_total);
  w.u8(m.sqp_status); w.u8(m.qp_status); w.u8(m.measurement); w.u8(0);
  w.u16(m.qp_iterations); w.u16(m.sqp_iterations); w.u16(m.consecutive_failures);
  w.f64(m.kkt); w.f64(m.cost); w.u32(m.frames_ok);
  w.u16(m.bad_crc); w.u16(m.bad_length); w.u16(m.bad_type); w.u16(m.bad_sequence); w.u16(m.truncated);
  w.u32(m.stack_used);
  return w.ok() ? w.size() : 0;
}
inline bool decode(const std::uint8_t* buf, std::size_t n, TelemetryMsg& m) {
  if (n != payload_size(static_cast<std::uint8_t>(MessageType::Telemetry))) return false;
  WireReader r(buf, n);
  m.tick = r.u32(); m.cost_feedback = r.u32(); m.cost_total = r.u32();
  m.sqp_status = r.u8(); m.qp_status = r.u8(); m.measurement = r.u8(); (void)r.u8();
  m.qp_iterations = r.u16(); m.sqp_iterations = r.u16(); m.consecutive_failures = r.u16();
  m.kkt = r.f64(); m.cost = r.f64(); m.frames_ok = r.u32();
  m.bad_crc = r.u16(); m.bad_length = r.u16(); m.bad_type = r.u16(); m.bad_sequence = r.u16();
  m.truncated = r.u16(); m.stack_used = r.u32();
  return r.ok() && r.at_end();
}

// Encodes message + frame in one go; returns the frame size (0 on failure).
template <typename Msg>
std::size_t encode_message(MessageType type, std::uint16_t seq, const Msg& m, std::uint8_t* out, std::size_t cap) {
  std::array<std::uint8_t, kMaxPayload> payload{};
  const std::size_t n = encode(m, payload.data(), payload.size());
  return n == 0 ? 0 : encode_frame(type, seq, payload.data(), n, out, cap);
}

}  // namespace rocket::comm
