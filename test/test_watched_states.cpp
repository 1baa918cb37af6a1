#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/hand_table.hpp"
#include "wallfollow_rl/watched_states.hpp"

namespace wallfollow_rl
{
namespace
{
const std::string kShipped = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/watched_states.yaml";

std::string errorOf(const std::string& text)
{
  try
  {
    WatchedStates::fromYaml(text, "w.yaml");
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}

TEST(WatchedStates, ShippedFileHasThreeStatesPerActionAndTheHandTableGetsThemRight)
{
  const WatchedStates w = WatchedStates::load(kShipped);
  for (int a = 0; a < kNumActions; ++a)
  {
    const std::vector<int> states = w.statesOf(a);
    EXPECT_EQ(states.size(), 3U) << actionName(a);
    for (int s : states)
    {
      EXPECT_EQ(handWrittenAction(s), a) << StateSpace::label(s);
    }
  }
}

TEST(WatchedStates, RejectsBadFiles)
{
  EXPECT_NE(errorOf("turn_around: [\"right=good front=far diag=close left=far\"]").find("'turn_around' is not an action"),
            std::string::npos);
  EXPECT_NE(errorOf("straight: [\"right=ok\"]").find("'straight[0]' is not a state label"), std::string::npos);
  EXPECT_NE(errorOf("straight: [\"right=good front=far diag=close left=far\"]\n"
                    "hard_left: [\"right=good front=far diag=close left=far\"]")
                .find("listed twice"),
            std::string::npos);
  EXPECT_NE(errorOf("straight: []").find("non-empty list"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("w.yaml"), std::string::npos);
}

TEST(WatchedTally, CountsOnlyAUniqueCorrectMaximum)
{
  const WatchedStates w = WatchedStates::fromYaml("straight: [\"right=good front=far diag=close left=far\"]\n"
                                                  "hard_right: [\"right=far front=far diag=far left=far\"]",
                                                  "w.yaml");
  const int good = StateSpace::fromLabel("right=good front=far diag=close left=far");
  WatchedTally t;
  t.reset();
  t.observe(w, good, { 0, 0, 1, 0, 0 });   // correct
  t.observe(w, good, { 0, 0, 0, 0, 0 });   // tie: not learned
  t.observe(w, good, { 2, 0, 1, 0, 0 });   // wrong
  t.observe(w, good, { 0, 0, 1, 1, 0 });   // tie with the correct one
  t.observe(w, 0, { 0, 0, 1, 0, 0 });      // not watched
  EXPECT_EQ(t.visits(kStraight), 4U);
  EXPECT_DOUBLE_EQ(t.ratio(kStraight), 0.25);
  EXPECT_EQ(t.visits(kHardRight), 0U);
  EXPECT_TRUE(std::isnan(t.ratio(kHardRight)));
  EXPECT_EQ(w.correctAction(0), -1);
}

}  // namespace
}  // namespace wallfollow_rl
