#pragma once
// The flight software main loop of the target images: frames in over a byte link, the flight controller
// on every measurement, command + telemetry frames out. Link: `bool read_byte(std::uint8_t&, std::uint32_t
// timeout_ms)` (false on timeout) and `void write(const std::uint8_t*, std::size_t)`.
//
// Safety: only frames that pass the decoder (sync, type, length, CRC) and the sequence check are acted
// on; a measurement or an Initialize before a valid Config is ignored. Initialize (after Config, before
// the first measurement) runs the pre-flight solve outside the tick loop and answers with a Telemetry
// frame of tick comm::kPreflightTick; without it the first measurement starts cold. When measurements stop for
// link_timeout_ms, the controller is stepped without a measurement every tick period, which flies the previous
// plan and then the safe law (FlightController's fallbacks); those commands carry LinkState::Fallback. Ticks
// skipped between two measurements (lost frames) are coasted through (FlightController::coast).

#include <array>
#include <cstdint>

#include "firmware/app/flight_controller.hpp"
#include "firmware/comm/messages.hpp"
#include "firmware/targets/common/board.hpp"
#include "firmware/targets/common/config_from_message.hpp"
#include "firmware/targets/common/target_formulation.hpp"

namespace rocket::targets {

template <typename T, typename Dims, typename Link>
class PilLoop {
 public:
  using Flight = app::FlightController<T, Dims>;

  PilLoop(Flight& flight, Link& link) : flight_(flight), link_(link) {}

  // Runs forever (the host ends the emulator).
  [[noreturn]] void run() {
    for (;;) poll_once();
  }

  // One receive step: a byte (or a timeout) and whatever it completes.
  void poll_once() {
    std::uint8_t b = 0;
    const std::uint32_t timeout = measuring_ ? (in_fallback_ ? tick_ms_ : config_.link_timeout_ms) : 0U;
    if (!link_.read_byte(b, timeout)) {
      decoder_.abort_partial();
      if (measuring_) fallback_tick();
      return;
    }
    comm::DecodeResult r = decoder_.push(b);
    while (r != comm::DecodeResult::NeedMore) {
      if (r == comm::DecodeResult::FrameReady) handle(decoder_.frame());
      r = decoder_.poll();
    }
  }

  const comm::LinkErrorCounters& errors() const { return decoder_.errors(); }

 private:
  void handle(const comm::Frame& f) {
    comm::LinkErrorCounters& err = decoder_.errors();
    if (f.type == comm::MessageType::Config) {
      comm::ConfigMsg m;
      if (!comm::decode(f.payload.data(), f.length, m)) {
        ++err.bad_length;  // well-framed but invalid content
        return;
      }
      sequence_.reset();
      (void)sequence_.accept(f.seq, err);
      config_ = m;
      tick_ms_ = static_cast<std::uint32_t>(m.tick * 1000.0 + 0.5);
      flight_.configure(ocp_from_config<T>(m), target_sqp_settings<T>(), settings_from_config<T>(m), board_clock());
      configured_ = true;
      measuring_ = false;
      in_fallback_ = false;
      return;
    }
    if (f.type == comm::MessageType::Initialize && configured_) {
      if (!sequence_.accept(f.seq, err)) return;
      comm::InitializeMsg m;
      if (!comm::decode(f.payload.data(), f.length, m)) {
        ++err.bad_length;
        return;
      }
      preflight(m);
      return;
    }
    if (f.type != comm::MessageType::Measurement || !configured_) {
      ++err.bad_type;  // a target-to-host type, or a measurement / Initialize before any Config
      return;
    }
    if (!sequence_.accept(f.seq, err)) return;
    comm::MeasurementMsg m;
    if (!comm::decode(f.payload.data(), f.length, m)) {
      ++err.bad_length;
      return;
    }
    const model::State<T> x = to_state(m.state);
    // Ticks skipped by lost frames: the controller coasts through them on the command the actuators held.
    if (measuring_ && m.tick > last_tick_ + 1U) {
      const std::uint32_t gap = m.tick - last_tick_ - 1U;
      flight_.coast(gap > 1000U ? 1000 : static_cast<int>(gap));
    }
    measuring_ = true;
    in_fallback_ = false;
    last_tick_ = m.tick;
    step_and_reply(&x, m.tick, comm::LinkState::Ok);
  }

  // The wire's state (binary64, SI units) in the controller's scalar type.
  static model::State<T> to_state(const std::array<double, 6>& s) {
    model::State<T> x;
    for (int i = 0; i < 6; ++i) x[i] = static_cast<T>(s[static_cast<std::size_t>(i)]);
    return x;
  }

  // Pre-flight initialization: the cold-start solve at the expected initial state, off the tick loop.
  void preflight(const comm::InitializeMsg& m) {
    const model::State<T> x = to_state(m.state);
    const std::uint64_t c0 = cost_counter();
    const mpc::SqpStatus st = flight_.initialize(x, static_cast<int>(m.sqp_iterations));
    const std::uint64_t c1 = cost_counter();
    measuring_ = false;
    in_fallback_ = false;
    comm::TelemetryMsg t;
    t.tick = comm::kPreflightTick;
    t.cost_total = static_cast<std::uint32_t>(c1 - c0);
    t.cost_feedback = t.cost_total;
    t.sqp_status = static_cast<std::uint8_t>(st);
    const auto& stats = flight_.initialization_stats();
    t.qp_status = static_cast<std::uint8_t>(stats.qp_status);
    t.qp_iterations = comm::saturate16(static_cast<std::uint32_t>(stats.qp_iterations));
    t.sqp_iterations = comm::saturate16(static_cast<std::uint32_t>(stats.sqp_iterations));
    t.kkt = static_cast<double>(stats.kkt);
    t.cost = static_cast<double>(stats.objective);
    send_telemetry(t);
  }

  void fallback_tick() {
    in_fallback_ = true;
    ++last_tick_;
    step_and_reply(nullptr, last_tick_, comm::LinkState::Fallback);
  }

  // x: the measurement, or nullptr when none arrived (the controller flies its fallbacks).
  void step_and_reply(const model::State<T>* x, std::uint32_t tick, comm::LinkState link) {
    // The command goes out before the preparation of the next tick.
    const std::uint64_t c0 = cost_counter();
    const app::ControlOutput<T> o = x != nullptr ? flight_.feedback(*x) : flight_.feedback_without_measurement();
    const std::uint64_t c1 = cost_counter();
    comm::CommandMsg cmd;
    cmd.tick = tick;
    cmd.thrust = static_cast<double>(o.command.thrust);
    cmd.nozzle = static_cast<double>(o.command.nozzle);
    cmd.status = static_cast<std::uint8_t>(o.status);
    cmd.link = link;
    std::uint8_t buf[comm::kMaxFrame];
    const std::size_t n = comm::encode_message(comm::MessageType::Command, tx_seq_++, cmd, buf, sizeof buf);
    link_.write(buf, n);
    const std::uint64_t c2 = cost_counter();
    (void)flight_.prepare();
    const std::uint64_t c3 = cost_counter();

    comm::TelemetryMsg t;
    t.tick = tick;
    t.cost_total = static_cast<std::uint32_t>((c1 - c0) + (c3 - c2));  // the tick's computation, the link excluded
    t.cost_feedback = static_cast<std::uint32_t>(c1 - c0);
    t.sqp_status = static_cast<std::uint8_t>(o.telemetry.sqp_status);
    t.qp_status = static_cast<std::uint8_t>(o.telemetry.qp_status);
    t.measurement = static_cast<std::uint8_t>(o.telemetry.measurement);
    t.qp_iterations = comm::saturate16(static_cast<std::uint32_t>(o.telemetry.qp_iterations));
    t.sqp_iterations = comm::saturate16(static_cast<std::uint32_t>(o.telemetry.sqp_iterations));
    t.consecutive_failures = comm::saturate16(static_cast<std::uint32_t>(o.telemetry.consecutive_failures));
    t.kkt = static_cast<double>(o.telemetry.kkt);
    t.cost = static_cast<double>(o.telemetry.cost);
    send_telemetry(t);
  }

  // Adds the link counters and the stack mark to t and sends it.
  void send_telemetry(comm::TelemetryMsg& t) {
    const comm::LinkErrorCounters& e = decoder_.errors();
    t.frames_ok = decoder_.frames_ok();
    t.bad_crc = comm::saturate16(e.bad_crc);
    t.bad_length = comm::saturate16(e.bad_length);
    t.bad_type = comm::saturate16(e.bad_type);
    t.bad_sequence = comm::saturate16(e.bad_sequence);
    t.truncated = comm::saturate16(e.truncated);
    t.stack_used = stack_used();
    std::uint8_t buf[comm::kMaxFrame];
    const std::size_t n = comm::encode_message(comm::MessageType::Telemetry, tx_seq_++, t, buf, sizeof buf);
    link_.write(buf, n);
  }

  Flight& flight_;
  Link& link_;
  comm::FrameDecoder decoder_{};
  comm::SequenceCheck sequence_{};
  comm::ConfigMsg config_{};
  std::uint32_t tick_ms_ = 20;
  std::uint32_t last_tick_ = 0;
  std::uint16_t tx_seq_ = 0;
  bool configured_ = false;
  bool measuring_ = false;
  bool in_fallback_ = false;
};

}  // namespace rocket::targets
