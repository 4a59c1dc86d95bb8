// Portable random numbers (campaign sampling, measurement noise): the same seed gives the same numbers with
// any compiler and standard library (std:: distributions are implementation-defined, so none is used here).
//   SplitMix64   seeds a generator (of one campaign run from (campaign seed, run index))
//   Xoshiro256ss the generator (xoshiro256**, Blackman and Vigna)
#pragma once

#include <cmath>
#include <cstdint>

namespace rocket::sim {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }

 private:
  std::uint64_t state_;
};

class Xoshiro256ss {
 public:
  // Seeded through SplitMix64 (any seed, 0 included, gives a good state).
  explicit Xoshiro256ss(std::uint64_t seed) {
    SplitMix64 sm(seed);
    for (std::uint64_t& w : s_) {
      w = sm.next();
    }
  }

  // The stream of run `run` of a campaign with seed `seed`: depends on (seed, run) only.
  static Xoshiro256ss for_run(std::uint64_t seed, std::uint64_t run) {
    SplitMix64 mix(seed);
    const std::uint64_t base = mix.next();
    return Xoshiro256ss(base ^ (run * 0xD1B54A32D192ED03ULL + 0x8CB92BA72F3D8DD7ULL));
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5U, 7) * 9U;
    const std::uint64_t t = s_[1] << 17U;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1): the top 53 bits.
  double uniform01() { return static_cast<double>(next() >> 11U) * 0x1.0p-53; }

  // Uniform in [lo, hi] (lo when lo == hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  // Standard normal (Box-Muller: two uniforms per sample, the cosine branch).
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  // Uniform integer in [lo, hi] (inclusive, hi >= lo), by rejection (no modulo bias).
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1U;
    if (span == 0U) {  // the full 64-bit range
      return static_cast<std::int64_t>(next());
    }
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
    std::uint64_t r = next();
    while (r >= limit) {
      r = next();
    }
    return lo + static_cast<std::int64_t>(r % span);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << static_cast<unsigned>(k)) | (x >> static_cast<unsigned>(64 - k));
  }
  std::uint64_t s_[4];
};

}  // namespace rocket::sim
