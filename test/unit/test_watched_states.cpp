#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/hand_table.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/watched_states.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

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
      EXPECT_EQ(handWrittenAction(s), a) << paperStateSpace().label(s);
    }
  }
}

// The states that some scan can produce: piecewise-constant 360-beam scans with levels in every bin
// of every sector. The sectors overlap (the right diagonal lies inside the right and front
// sectors), so not every one of the 60 labels can occur.
std::set<int> reachableStates(const StateConfig& config)
{
  const StateSpace space(config);
  const std::vector<float> levels = { 0.2F, 0.4F, 0.48F, 0.52F, 0.6F, 0.7F, 0.8F, 1.2F, 3.0F, 0.0F };
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pieces(1, 12);
  std::uniform_int_distribution<int> beam(0, 359);
  std::uniform_int_distribution<std::size_t> level(0, levels.size() - 1);
  std::vector<float> ranges(360);
  ScanView scan;
  scan.angle_increment = M_PI / 180.0;
  scan.range_min = 0.12;
  scan.range_max = 3.5;
  scan.ranges = ranges.data();
  scan.size = ranges.size();
  std::set<int> reached;
  for (int i = 0; i < 200000; ++i)
  {
    std::fill(ranges.begin(), ranges.end(), levels[level(rng)]);
    for (int p = pieces(rng); p > 0; --p)
    {
      const int from = beam(rng);
      const int length = beam(rng) / 2;
      const float value = levels[level(rng)];
      for (int k = 0; k < length; ++k)
      {
        ranges[(from + k) % 360] = value;
      }
    }
    reached.insert(space.stateOf(scan, kStraight));
  }
  return reached;
}

TEST(WatchedStates, EveryShippedStateCanOccur)
{
  const std::set<int> reached = reachableStates(StateConfig());
  // A diagonal reading under 0.5 m lies in the right or the front sector, so these never occur.
  EXPECT_EQ(reached.count(paperStateSpace().fromLabel("right=tilted_far front=far diag=close left=far")), 0U);
  EXPECT_EQ(reached.count(paperStateSpace().fromLabel("right=far front=medium diag=close left=close")), 0U);
  EXPECT_EQ(reached.count(paperStateSpace().fromLabel("right=good front=far diag=far left=far")), 1U);
  const WatchedStates w = WatchedStates::load(kShipped);
  for (int a = 0; a < kNumActions; ++a)
  {
    for (int s : w.statesOf(a))
    {
      EXPECT_EQ(reached.count(s), 1U) << actionName(a) << ": " << paperStateSpace().label(s) << " cannot occur";
    }
  }
}

TEST(WatchedStates, RejectsBadFiles)
{
  EXPECT_NE(
      errorOf("turn_around: [\"right=good front=far diag=close left=far\"]").find("unknown key 'turn_around' (an action name"),
      std::string::npos);
  EXPECT_NE(errorOf("straight: [\"right=ok\"]").find("'straight[0]' is not a state label"), std::string::npos);
  EXPECT_NE(errorOf("straight: [\"right=good front=far diag=close left=far\"]\n"
                    "hard_left: [\"right=good front=far diag=close left=far\"]")
                .find("listed twice"),
            std::string::npos);
  EXPECT_NE(errorOf("straight: []").find("non-empty list"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("w.yaml"), std::string::npos);
}

// A misspelt action name (the file's keys) in a watched-states file: the error names the file, the
// key's line and the key.
TEST(WatchedStates, MisspeltKeyNamesFileLineAndKey)
{
  const std::string text =
      "straight:\n  - \"right=good front=far diag=far left=far\"\n"
      "slight_rigth:\n  - \"right=tilted_far front=far diag=far left=far\"\n";
  try
  {
    WatchedStates::fromYaml(text, "config/mine.yaml");
    FAIL() << "accepted a misspelt key";
  }
  catch (const ConfigError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("watched-states file 'config/mine.yaml': line 3: unknown key 'slight_rigth' (an action name"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("unknown key"), std::string::npos) << what;
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "slight_rigth");
  }
}

TEST(WatchedTally, CountsOnlyAUniqueCorrectMaximum)
{
  const WatchedStates w = WatchedStates::fromYaml(
      "straight: [\"right=good front=far diag=close left=far\"]\n"
      "hard_right: [\"right=far front=far diag=far left=far\"]",
      "w.yaml");
  const int good = paperStateSpace().fromLabel("right=good front=far diag=close left=far");
  WatchedTally t;
  t.reset();
  t.observe(w, good, { 0, 0, 1, 0, 0 });  // correct
  t.observe(w, good, { 0, 0, 0, 0, 0 });  // tie: not learned
  t.observe(w, good, { 2, 0, 1, 0, 0 });  // wrong
  t.observe(w, good, { 0, 0, 1, 1, 0 });  // tie with the correct one
  t.observe(w, 0, { 0, 0, 1, 0, 0 });     // not watched
  EXPECT_EQ(t.visits(kStraight), 4U);
  EXPECT_DOUBLE_EQ(t.ratio(kStraight), 0.25);
  EXPECT_EQ(t.visits(kHardRight), 0U);
  EXPECT_TRUE(std::isnan(t.ratio(kHardRight)));
  EXPECT_EQ(w.correctAction(0), -1);
}

}  // namespace
}  // namespace wallfollow_rl
