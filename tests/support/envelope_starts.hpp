#pragma once
// Start states across the landing envelope of the external contract (docs/cli.md, "The landing
// envelope"): corners that combine distance from the pad, tilt and drift away from it, the centre, and
// fixed-seed random points. Shared by the closed-loop envelope test and the full-mode SQP test.

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "firmware/model/model_types.hpp"
#include "host_sim/scenario/landing_envelope.hpp"

namespace rocket::test {

using EnvelopeState = model::State<double>;  // [x, y, alpha, vx, vy, alpha_rate], SI

struct EnvelopeStart {
  std::string name;
  EnvelopeState state;
};

// How GoogleTest prints a test parameter (and so the CTest test names): the start's name, instead of its
// bytes, padding included.
inline void PrintTo(const EnvelopeStart& s, std::ostream* os) { *os << s.name; }

// Envelope box: lower and upper bounds (SI), the contract's (host_sim/scenario/landing_envelope.hpp).
inline constexpr std::array<double, 6> kEnvelopeLow = sim::kLandingEnvelope.low;
inline constexpr std::array<double, 6> kEnvelopeHigh = sim::kLandingEnvelope.high;

inline EnvelopeState envelope_state(double x, double y, double a, double vx, double vy, double w) {
  EnvelopeState s;
  s << x, y, a, vx, vy, w;
  return s;
}

// Deterministic on every platform (std:: distributions are not): 64-bit LCG, top 53 bits.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::uint64_t state_;
};

// A uniform random point of the envelope box.
inline EnvelopeState random_envelope_state(Lcg& rng) {
  EnvelopeState s;
  for (std::size_t j = 0; j < 6; ++j)
    s[static_cast<Eigen::Index>(j)] = kEnvelopeLow[j] + rng.uniform() * (kEnvelopeHigh[j] - kEnvelopeLow[j]);
  return s;
}

// A point of the envelope box by its ends: per component 'l' (low), 'h' (high) or 'm' (the middle).
inline EnvelopeState envelope_point(const char (&ends)[7]) {
  EnvelopeState s;
  for (std::size_t j = 0; j < 6; ++j) {
    const double lo = kEnvelopeLow[j], hi = kEnvelopeHigh[j];
    s[static_cast<Eigen::Index>(j)] = ends[j] == 'l' ? lo : ends[j] == 'h' ? hi : 0.5 * (lo + hi);
  }
  return s;
}

// Six corners, the centre and five random points (seed 20261213), in this order.
inline std::vector<EnvelopeStart> envelope_starts() {
  std::vector<EnvelopeStart> v;
  v.push_back({"corner_left_high_falling", envelope_point("lhhhlh")});
  v.push_back({"corner_right_high_falling", envelope_point("hhllll")});
  v.push_back({"corner_left_low_rising", envelope_point("llllhh")});
  v.push_back({"corner_right_low_rising", envelope_point("hlhhhl")});
  v.push_back({"corner_left_low_falling", envelope_point("llhlll")});
  v.push_back({"corner_right_high_rising_away", envelope_point("hhhhhh")});
  v.push_back({"centre", envelope_point("mmmmmm")});
  Lcg rng(20261213);
  for (int i = 0; i < 5; ++i) v.push_back({"random_" + std::to_string(i), random_envelope_state(rng)});
  return v;
}

}  // namespace rocket::test
