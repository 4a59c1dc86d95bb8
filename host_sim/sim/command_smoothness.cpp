#include "host_sim/sim/command_smoothness.hpp"

#include <cmath>

namespace rocket::sim {

void CommandSmoothness::add(double command) {
  if (has_last_) {
    const double move = command - last_;
    total_variation_ += std::abs(move);
    if (std::abs(move) > kDeadband) {
      const int direction = move > 0.0 ? 1 : -1;
      if (direction_ != 0 && direction != direction_) ++reversals_;
      direction_ = direction;
    }
  }
  last_ = command;
  has_last_ = true;
}

}  // namespace rocket::sim
