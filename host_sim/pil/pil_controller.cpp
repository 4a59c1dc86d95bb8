#include "host_sim/pil/pil_controller.hpp"

#include <chrono>
#include <stdexcept>

#include "firmware/app/controller_status.hpp"
#include "host_sim/pil/target_config.hpp"

namespace rocket::sim::pil {

PilController::PilController(ByteLink& link, std::string target, int reply_timeout_ms)
    : link_(link), target_(std::move(target)), reply_timeout_ms_(reply_timeout_ms) {}

template <typename Msg>
void PilController::send_message(comm::MessageType type, const Msg& m) {
  std::uint8_t buf[comm::kMaxFrame];
  const std::size_t n = comm::encode_message(type, tx_seq_++, m, buf, sizeof buf);
  if (n == 0) throw std::runtime_error("pil: frame encoding failed");
  link_.write_all(buf, n);
}

void PilController::reset(const Scenario& scenario) {
  send_message(comm::MessageType::Config, config_from_scenario(scenario));
  tick_ = 0;
  telemetry_.clear();
  last_ = ControllerOutput{};
  last_.thrust = scenario.vehicle.thrust_min;
  consecutive_missed_ = 0;
  missed_replies_ = 0;
  link_lost_ = false;
  send_message(comm::MessageType::Initialize, initialize_from_scenario(scenario));
  if (!await_reply(comm::kPreflightTick, nullptr, preflight_, 20 * reply_timeout_ms_)) {
    throw std::runtime_error("pil: no reply from the target to the pre-flight initialization");
  }
}

bool PilController::await_reply(std::uint32_t tick, comm::CommandMsg* cmd, comm::TelemetryMsg& tel, int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  bool have_cmd = cmd == nullptr;
  bool have_tel = false;
  std::uint8_t buf[256];
  while (!(have_cmd && have_tel)) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    const std::size_t n = link_.read_some(buf, sizeof buf, static_cast<int>(left.count()));
    for (std::size_t i = 0; i < n; ++i) {
      comm::DecodeResult r = decoder_.push(buf[i]);
      while (r != comm::DecodeResult::NeedMore) {
        if (r == comm::DecodeResult::FrameReady) {
          const comm::Frame& f = decoder_.frame();
          if (rx_sequence_.accept(f.seq, decoder_.errors())) {
            if (cmd != nullptr && f.type == comm::MessageType::Command &&
                comm::decode(f.payload.data(), f.length, *cmd) && cmd->tick == tick) {
              have_cmd = true;
            } else if (f.type == comm::MessageType::Telemetry && comm::decode(f.payload.data(), f.length, tel) &&
                       tel.tick == tick) {
              have_tel = true;
            }
          }
        }
        r = decoder_.poll();
      }
    }
  }
  return true;
}

ControllerOutput PilController::step(double /*t*/, const Vec6& measurement) {
  const std::uint32_t tick = tick_++;
  if (link_lost_) return held("link_lost");
  comm::MeasurementMsg m;
  m.tick = tick;
  for (std::size_t i = 0; i < 6; ++i) m.state[i] = measurement[static_cast<Eigen::Index>(i)];
  comm::CommandMsg cmd;
  comm::TelemetryMsg tel;
  bool answered = false;
  try {
    send_message(comm::MessageType::Measurement, m);
    answered = await_reply(tick, &cmd, tel, reply_timeout_ms_);
  } catch (const std::runtime_error&) {  // the peer closed the link
    link_lost_ = true;
    return held("link_lost");
  }
  if (!answered) {
    if (++consecutive_missed_ >= kMaxMissedReplies) link_lost_ = true;
    return held("no_reply");
  }
  consecutive_missed_ = 0;
  telemetry_.push_back(tel);
  ControllerOutput out;
  out.thrust = cmd.thrust;
  out.nozzle = cmd.nozzle;
  out.status = cmd.status <= static_cast<std::uint8_t>(app::ControllerStatus::InvalidMeasurement)
                   ? app::to_string(static_cast<app::ControllerStatus>(cmd.status))
                   : "unknown";
  out.iterations = tel.qp_iterations;
  out.cost = tel.cost;
  out.kkt = tel.kkt;
  last_ = out;
  return out;
}

ControllerOutput PilController::held(const char* status) {
  ++missed_replies_;
  ControllerOutput out;
  out.thrust = last_.thrust;
  out.nozzle = last_.nozzle;
  out.status = status;
  return out;
}

}  // namespace rocket::sim::pil
