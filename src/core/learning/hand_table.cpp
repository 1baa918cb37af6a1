#include "wallfollow_rl/hand_table.hpp"
#include "wallfollow_rl/q_table_file.hpp"

namespace wallfollow_rl
{

int handWrittenAction(int state)
{
  const StateComponents c = paperStateSpace().components(state);
  constexpr int kFrontClose = 0;
  if (c.front == kFrontClose)
  {
    return kHardLeft;
  }
  // Right bins in order close, tilted_close, good, tilted_far, far.
  constexpr int kByRight[kRightBins] = { kSlightLeft, kSlightLeft, kStraight, kSlightRight, kHardRight };
  return kByRight[c.right];
}

QTableFile handWrittenTable(const std::string& package_version)
{
  QTableFile file;
  for (int s = 0; s < kNumStates; ++s)
  {
    file.table.at(s, handWrittenAction(s)) = 1.0;
  }
  file.metadata.algorithm = "hand_written";
  file.metadata.package_version = package_version;
  // The paper's 60 states and actions: the default configuration.
  file.metadata.note =
      "front close: hard_left; right close/tilted_close: slight_left; good: straight; tilted_far: slight_right; "
      "far: hard_right";
  return file;
}

}  // namespace wallfollow_rl
