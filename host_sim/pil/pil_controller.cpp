#include "host_sim/pil/pil_controller.hpp"

#include <chrono>
#include <stdexcept>

#include "firmware/app/controller_status.hpp"
#include "host_sim/pil/target_config.hpp"

namespace rocket::sim::pil {

PilController::PilController(TcpLink& link, std::string target, int reply_timeout_ms)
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
  send_message(comm::MessageType::Initialize, initialize_from_scenario(scenario));
  await_reply(comm::kPreflightTick, nullptr, preflight_, 20 * reply_timeout_ms_);
}

void PilController::await_reply(std::uint32_t tick, comm::CommandMsg* cmd, comm::TelemetryMsg& tel, int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  bool have_cmd = cmd == nullptr;
  bool have_tel = false;
  std::uint8_t buf[256];
  while (!(have_cmd && have_tel)) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      throw std::runtime_error(tick == comm::kPreflightTick
                                   ? std::string("pil: no reply from the target to the pre-flight initialization")
                                   : "pil: no reply from the target for tick " + std::to_string(tick));
    }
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
}

ControllerOutput PilController::step(double /*t*/, const Vec6& measurement) {
  comm::MeasurementMsg m;
  m.tick = tick_;
  for (std::size_t i = 0; i < 6; ++i) m.state[i] = measurement[static_cast<Eigen::Index>(i)];
  send_message(comm::MessageType::Measurement, m);

  comm::CommandMsg cmd;
  comm::TelemetryMsg tel;
  await_reply(tick_, &cmd, tel, reply_timeout_ms_);
  telemetry_.push_back(tel);
  ++tick_;
  ControllerOutput out;
  out.thrust = cmd.thrust;
  out.nozzle = cmd.nozzle;
  out.status = cmd.status <= static_cast<std::uint8_t>(app::ControllerStatus::InvalidMeasurement)
                   ? app::to_string(static_cast<app::ControllerStatus>(cmd.status))
                   : "unknown";
  out.iterations = tel.qp_iterations;
  out.cost = tel.cost;
  out.kkt = tel.kkt;
  return out;
}

}  // namespace rocket::sim::pil
