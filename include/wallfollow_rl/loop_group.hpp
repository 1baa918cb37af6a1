// Loops of several nodelets on one thread (docs/nodes.md, "One thread"). A nodelet's loop runs on a
// thread of its own (LoopNodelet); in lockstep the simulator and the learner then hand every scan
// and every command from one thread to the other, two wake-ups a step that cost more than the
// step's work. Nodelets that name the same loop group (~loop_group) instead hand their loops to the
// group's thread, which runs one pass of each in turn: a message published in one pass is handled
// in the next, without a thread switch. Each pass keeps its loop's own order, so the runs are the
// same step for step.
#pragma once

#include <ros/ros.h>

#include <functional>
#include <string>

#include "wallfollow_rl/loop_pass.hpp"

namespace wallfollow_rl
{

// One pass of a loop: handles the callbacks queued (waiting up to `wait` when none are) and does
// what the loop does after them.
using LoopPassFunction = std::function<LoopPass(ros::WallDuration wait)>;

// Runs `pass` on the thread of the group `name` (made when the group's first member joins, ended
// when its last leaves), in turn with the group's other members, until it returns kDone; returns
// then. The passes wait only when a whole round of them was idle. An exception thrown by `pass`
// ends this member and is thrown here.
void runInLoopGroup(const std::string& name, const LoopPassFunction& pass);

}  // namespace wallfollow_rl
