// One pass of a node's loop: what the ROS adapters (LearnerRos::pass, SimulatorRos::lockstepPass)
// return and a driver of their loops reads. The adapters only expose the pass; who runs it -- the
// node's own loop, a nodelet's thread or a loop group of nodelets (loop_group.hpp) -- stands above
// them and is not known to them.
#pragma once

namespace wallfollow_rl
{

// What one pass of a loop did.
enum class LoopPass
{
  kBusy,  // handled a callback or did work: the next pass should not wait
  kIdle,  // nothing queued, nothing done
  kDone,  // the loop has ended
};

}  // namespace wallfollow_rl
