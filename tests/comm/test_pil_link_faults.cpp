// Link faults against the target's flight loop (firmware/targets/common/pil_loop.hpp, built here for the Linux
// board): corrupted, truncated, duplicated, reordered and lost measurement frames, and a host that stops
// sending. Every command the loop sends is finite and inside the actuator box; a fault costs at most the
// ticks it hits; the loop answers the first good frame after it with a command from its own solve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

#include "firmware/targets/common/pil_loop.hpp"
#include "host_sim/instances/landing_f64.hpp"

namespace rocket::comm {
namespace {

using T = double;
using Dims = mpc::LandingOcpDims;
using Flight = app::FlightController<T, Dims>;

// The target's byte link, scripted: read_byte returns the queued host bytes, then "timeout" (false).
struct ScriptedLink {
  std::deque<std::uint8_t> rx;   // host -> target, not yet read
  std::vector<std::uint8_t> tx;  // target -> host
  bool read_byte(std::uint8_t& b, std::uint32_t /*timeout_ms*/) {
    if (rx.empty()) return false;
    b = rx.front();
    rx.pop_front();
    return true;
  }
  void write(const std::uint8_t* data, std::size_t n) { tx.insert(tx.end(), data, data + n); }
};

using Loop = targets::PilLoop<T, Dims, ScriptedLink>;
using Bytes = std::vector<std::uint8_t>;

bool own_solve(std::uint8_t status) {
  return status == static_cast<std::uint8_t>(app::ControllerStatus::Optimal) ||
         status == static_cast<std::uint8_t>(app::ControllerStatus::SuboptimalSolve);
}

struct LinkFaults : ::testing::Test {
  static Flight& flight() {
    static Flight f;  // large: static storage, as on the target
    return f;
  }

  void SetUp() override {
    const auto v = mpc::landing_config<T>().vehicle;
    config.tick = 0.02;
    config.pad_x = 400.0;
    config.mass = v.mass;
    config.length = v.length;
    config.width = v.width;
    config.gravity = v.gravity;
    config.thrust_min = v.thrust_min;
    config.thrust_max = v.thrust_max;
    config.nozzle_max = v.nozzle_max;
    x << 100, 600, 1.04, 0, 0, 0;
    send(frame(MessageType::Config, config));
    InitializeMsg init;
    for (std::size_t i = 0; i < 6; ++i) init.state[i] = x[static_cast<Eigen::Index>(i)];
    send(frame(MessageType::Initialize, init));
    pump();
    (void)replies();  // the pre-flight Telemetry
  }

  template <typename Msg>
  Bytes frame(MessageType type, const Msg& m) {
    Bytes b(kMaxFrame);
    b.resize(encode_message(type, seq++, m, b.data(), b.size()));
    return b;
  }
  Bytes measurement() {
    MeasurementMsg m;
    m.tick = tick;
    for (std::size_t i = 0; i < 6; ++i) m.state[i] = x[static_cast<Eigen::Index>(i)];
    return frame(MessageType::Measurement, m);
  }
  void send(const Bytes& b) { link.rx.insert(link.rx.end(), b.begin(), b.end()); }
  // The target reads everything queued (no receive timeout passes).
  void pump() {
    while (!link.rx.empty()) loop.poll_once();
  }
  // One receive timeout passes with nothing on the line.
  void silence() { loop.poll_once(); }

  // The commands the target sent since the last call, each checked: finite and inside the actuator box.
  std::vector<CommandMsg> replies() {
    std::vector<CommandMsg> cmds;
    for (std::uint8_t byte : link.tx) {
      DecodeResult r = host_decoder.push(byte);
      while (r != DecodeResult::NeedMore) {
        if (r == DecodeResult::FrameReady && host_decoder.frame().type == MessageType::Command) {
          CommandMsg c;
          EXPECT_TRUE(decode(host_decoder.frame().payload.data(), host_decoder.frame().length, c));
          EXPECT_TRUE(std::isfinite(c.thrust) && std::isfinite(c.nozzle));
          EXPECT_GE(c.thrust, config.thrust_min);
          EXPECT_LE(c.thrust, config.thrust_max);
          EXPECT_LE(std::fabs(c.nozzle), config.nozzle_max);
          cmds.push_back(c);
        }
        r = host_decoder.poll();
      }
    }
    link.tx.clear();
    return cmds;
  }
  // The plant over one tick under the last command received (held when none came).
  void advance(const std::vector<CommandMsg>& cmds) {
    if (!cmds.empty()) held = model::Input<T>(cmds.back().thrust, cmds.back().nozzle);
    x = model::rk4_step<20>(x, held, model::model_parameters(flight().ocp().vehicle), config.tick);
    ++tick;
  }
  // A clean tick: exactly one command, for this tick, from the target's own solve.
  void good_tick() {
    const std::uint32_t t = tick;
    send(measurement());
    pump();
    const auto cmds = replies();
    ASSERT_EQ(cmds.size(), 1U) << "tick " << t;
    EXPECT_EQ(cmds[0].tick, t);
    EXPECT_EQ(cmds[0].link, LinkState::Ok);
    EXPECT_TRUE(own_solve(cmds[0].status)) << "tick " << t << " status " << int{cmds[0].status};
    advance(cmds);
  }
  // A tick whose measurement frame is damaged by `fault`; returns the commands it produced.
  template <typename Fault>
  std::vector<CommandMsg> faulty_tick(Fault fault) {
    Bytes b = measurement();
    fault(b);
    send(b);
    pump();
    auto cmds = replies();
    advance(cmds);
    return cmds;
  }

  ConfigMsg config;
  ScriptedLink link;
  Loop loop{flight(), link};
  FrameDecoder host_decoder;
  std::uint16_t seq = 0;
  std::uint32_t tick = 0;
  model::State<T> x;
  model::Input<T> held{0.0, 0.0};
};

TEST_F(LinkFaults, CorruptedFramesAreDroppedAndTheNextGoodFrameIsAnswered) {
  for (int i = 0; i < 5; ++i) good_tick();
  for (std::size_t byte : {2U, 3U, 6U, 20U, 40U}) {  // length, type, payload bytes
    const auto cmds = faulty_tick([byte](Bytes& b) { b[byte % b.size()] ^= 0x5A; });
    EXPECT_TRUE(cmds.empty());
    good_tick();
  }
  EXPECT_GT(loop.errors().bad_crc + loop.errors().bad_length + loop.errors().bad_type, 0U);
  EXPECT_EQ(loop.errors().lost, 5U);  // the sequence skipped the five dropped frames
}

TEST_F(LinkFaults, TruncatedFrameIsDroppedAndTheFrameAfterItSurvives) {
  for (int i = 0; i < 5; ++i) good_tick();
  for (int i = 0; i < 3; ++i) {
    const auto cmds = faulty_tick([](Bytes& b) { b.resize(b.size() / 2); });
    EXPECT_TRUE(cmds.empty());
    good_tick();
  }
}

TEST_F(LinkFaults, DuplicatedFrameIsAnsweredOnce) {
  for (int i = 0; i < 5; ++i) good_tick();
  const std::uint32_t bad_sequence = loop.errors().bad_sequence;
  for (int i = 0; i < 3; ++i) {
    const auto cmds = faulty_tick([](Bytes& b) {
      const Bytes copy = b;
      b.insert(b.end(), copy.begin(), copy.end());
    });
    EXPECT_EQ(cmds.size(), 1U);
  }
  EXPECT_EQ(loop.errors().bad_sequence, bad_sequence + 3U);
  good_tick();
}

TEST_F(LinkFaults, ReorderedFramesKeepTheNewerAndDropTheOlder) {
  for (int i = 0; i < 5; ++i) good_tick();
  const Bytes older = measurement();  // tick k, held back
  advance({});                        // tick k passes without a frame
  const Bytes newer = measurement();  // tick k + 1 arrives first
  send(newer);
  send(older);
  pump();
  const auto cmds = replies();
  ASSERT_EQ(cmds.size(), 1U);
  EXPECT_EQ(cmds[0].tick, tick);
  EXPECT_TRUE(own_solve(cmds[0].status));
  advance(cmds);
  EXPECT_GE(loop.errors().bad_sequence, 1U);
  good_tick();
}

TEST_F(LinkFaults, LostFramesCostOnlyTheirTicks) {
  for (int i = 0; i < 5; ++i) good_tick();
  for (int lost = 1; lost <= 4; ++lost) {
    for (int i = 0; i < lost; ++i) EXPECT_TRUE(faulty_tick([](Bytes& b) { b.clear(); }).empty());
    good_tick();
  }
  EXPECT_EQ(loop.errors().lost, 10U);
}

TEST_F(LinkFaults, SilentHostGetsFallbackCommandsAndTheLoopResumes) {
  for (int i = 0; i < 5; ++i) good_tick();
  for (int i = 0; i < 60; ++i) {  // the first timeout is link_timeout_ms, then one per tick period
    silence();
    const auto cmds = replies();
    ASSERT_EQ(cmds.size(), 1U);
    EXPECT_EQ(cmds[0].link, LinkState::Fallback);
    EXPECT_EQ(cmds[0].status, static_cast<std::uint8_t>(app::ControllerStatus::InvalidMeasurement));
    advance(cmds);
  }
  good_tick();
}

}  // namespace
}  // namespace rocket::comm
