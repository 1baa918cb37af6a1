// Checks which command a lockstep sample really had. Commands carry no stamp, so the evaluator
// pairs them with scans in arrival order; a connection that came up late (the first commands
// never arrived) or a command still in flight at a reset shifts that pairing for the whole run.
// In the simulator the robot turns at exactly the commanded rate unless it touches a wall, so the
// ground-truth yaw change over each interval tells which command was applied. ROS-free.
#pragma once

#include <cstddef>
#include <vector>

namespace wallfollow_rl
{

struct CommandAlignment
{
  int shift = 0;              // sample i had command index_i + shift
  double error_before = 0.0;  // mean |w_command - w_ground_truth| with the arrival-order pairing (rad/s)
  double error_after = 0.0;   // the same with `shift`
  std::size_t intervals = 0;  // intervals compared
};

// `t`, `yaw`: sample times (s) and ground-truth yaw (rad); `index`: the command each sample was
// paired with (-1: none); `w`: every command's angular velocity in arrival order; `usable`: per
// interval i (samples i -> i+1), whether it shows the command (no contact, no reset, not clamped).
// Tries shifts in [-max_shift, max_shift] and keeps 0 unless another one at least halves the error.
CommandAlignment alignCommands(const std::vector<double>& t, const std::vector<double>& yaw,
                               const std::vector<long>& index, const std::vector<double>& w,
                               const std::vector<bool>& usable, int max_shift);

}  // namespace wallfollow_rl
