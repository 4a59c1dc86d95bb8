// How smooth one command channel is over a run: its total variation and how often it reverses direction.
#pragma once

#include <cstdint>

namespace rocket::sim {

class CommandSmoothness {
 public:
  // Moves of at most this size [command units] neither count as a reversal nor set a direction; they still
  // add to the total variation.
  static constexpr double kDeadband = 1.0e-6;

  // The command of the next tick (a finite value).
  void add(double command);

  double total_variation() const { return total_variation_; }  // sum of |u_k - u_{k-1}|
  std::int64_t reversals() const { return reversals_; }        // sign changes of the moves beyond the deadband

 private:
  bool has_last_ = false;
  double last_ = 0.0;
  int direction_ = 0;  // sign of the last move beyond the deadband (0: none yet)
  double total_variation_ = 0.0;
  std::int64_t reversals_ = 0;
};

}  // namespace rocket::sim
