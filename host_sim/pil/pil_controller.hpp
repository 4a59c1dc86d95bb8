// The simulator's controller that is the flight target: every step() sends the measurement frame over
// the link and waits (lockstep) for that tick's command and telemetry frames.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware/comm/messages.hpp"
#include "host_sim/pil/tcp_link.hpp"
#include "host_sim/sim/controller.hpp"

namespace rocket::sim::pil {

class PilController final : public Controller {
 public:
  // `link` is connected to the target image; reply_timeout_ms bounds each wait (the pre-flight solve, a
  // cold start, gets 20x that).
  PilController(TcpLink& link, std::string target, int reply_timeout_ms);

  // Config, then Initialize (the pre-flight solve at the scenario's initial state) and its Telemetry.
  void reset(const Scenario& scenario) override;
  ControllerOutput step(double t, const Vec6& measurement) override;
  std::string name() const override { return "pil-" + target_; }

  const std::vector<comm::TelemetryMsg>& telemetry() const { return telemetry_; }  // one per tick
  const comm::TelemetryMsg& preflight() const { return preflight_; }  // of the pre-flight solve
  const comm::LinkErrorCounters& host_errors() const { return decoder_.errors(); }   // rejected by the host

 private:
  void send(comm::MessageType type, const std::uint8_t* payload, std::size_t n);
  template <typename Msg>
  void send_message(comm::MessageType type, const Msg& m);
  // Reads frames until the Telemetry of `tick` (and, with cmd, the Command of `tick`) arrived; throws
  // after timeout_ms.
  void await_reply(std::uint32_t tick, comm::CommandMsg* cmd, comm::TelemetryMsg& tel, int timeout_ms);

  TcpLink& link_;
  std::string target_;
  int reply_timeout_ms_;
  comm::FrameDecoder decoder_{};
  comm::SequenceCheck rx_sequence_{};
  std::uint16_t tx_seq_ = 0;
  std::uint32_t tick_ = 0;
  std::vector<comm::TelemetryMsg> telemetry_;
  comm::TelemetryMsg preflight_{};
};

}  // namespace rocket::sim::pil
