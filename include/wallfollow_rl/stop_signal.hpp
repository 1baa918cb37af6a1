// SIGINT and SIGTERM as a request to stop, for nodes that must finish cleanly (the learner saves
// its table, the simulator and the recorder wait until the bag holds the last messages). Call
// installStopSignals() right after ros::init(..., ros::init_options::NoSigintHandler).
#pragma once

#include <csignal>

namespace wallfollow_rl
{

inline volatile std::sig_atomic_t g_stop_requested = 0;

// Installs the handlers; the returned flag becomes non-zero on the first SIGINT or SIGTERM.
inline const volatile std::sig_atomic_t& installStopSignals()
{
  const auto on_signal = [](int /*sig*/) { g_stop_requested = 1; };
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return g_stop_requested;
}

}  // namespace wallfollow_rl
