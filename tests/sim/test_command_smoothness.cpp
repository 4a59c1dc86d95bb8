// CommandSmoothness (host_sim/sim/command_smoothness.hpp): total variation and direction reversals.
#include <gtest/gtest.h>

#include "host_sim/sim/command_smoothness.hpp"

namespace rocket::sim {
namespace {

TEST(CommandSmoothness, ConstantAndMonotoneCommandsNeverReverse) {
  CommandSmoothness c;
  for (double u : {0.1, 0.1, 0.2, 0.3, 0.3, 0.35}) c.add(u);
  EXPECT_EQ(c.reversals(), 0);
  EXPECT_NEAR(c.total_variation(), 0.25, 1e-15);
}

TEST(CommandSmoothness, EveryChangeOfDirectionCountsOnce) {
  CommandSmoothness c;
  // up, down, down, up, (hold), up, down: three reversals, variation 0.4 + 0.4 + 0.1 + 0.3 + 0.2 + 0.5
  for (double u : {0.0, 0.4, 0.0, -0.1, 0.2, 0.2, 0.4, -0.1}) c.add(u);
  EXPECT_EQ(c.reversals(), 3);
  EXPECT_NEAR(c.total_variation(), 1.9, 1e-12);
}

TEST(CommandSmoothness, ChatterAtTheBoundsIsAReversalEveryTick) {
  CommandSmoothness c;
  for (int k = 0; k < 10; ++k) c.add(k % 2 == 0 ? 0.4 : -0.4);
  EXPECT_EQ(c.reversals(), 8);  // 9 moves, each against the one before
  EXPECT_NEAR(c.total_variation(), 9 * 0.8, 1e-12);
}

TEST(CommandSmoothness, MovesWithinTheDeadbandSetNoDirection) {
  CommandSmoothness c;
  const double tiny = 0.5 * CommandSmoothness::kDeadband;
  for (double u : {0.0, 0.1, 0.1 - tiny, 0.1, 0.2}) c.add(u);  // round-off wobble on a monotone rise
  EXPECT_EQ(c.reversals(), 0);
  EXPECT_NEAR(c.total_variation(), 0.2 + 2 * tiny, 1e-15);
}

}  // namespace
}  // namespace rocket::sim
