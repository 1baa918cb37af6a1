#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "wallfollow_rl/actions.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTol = 1e-12;

TEST(Actions, NamesAndRep103Signs)
{
  EXPECT_EQ(actionName(0), "hard_left");
  EXPECT_EQ(actionName(4), "hard_right");
  EXPECT_EQ(actionFromName("slight_right"), kSlightRight);
  EXPECT_EQ(actionFromName("left"), -1);
  EXPECT_GT(actionAngular(kHardLeft), 0.0);  // REP-103: positive angular.z turns left
  EXPECT_NEAR(actionAngular(kSlightLeft), M_PI / 4.0, kTol);
  EXPECT_EQ(actionAngular(kStraight), 0.0);
  EXPECT_NEAR(actionAngular(kHardRight), -M_PI / 2.0, kTol);
  EXPECT_THROW(actionName(5), std::out_of_range);
}

}  // namespace
}  // namespace wallfollow_rl
