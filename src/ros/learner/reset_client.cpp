// The simulator's reset service (reset_client.hpp).
#include "reset_client.hpp"

#include <string>

#include "wallfollow_rl/Reset.h"
#include "wallfollow_rl/wall_log.hpp"
#include "wallfollow_rl/simulator_services.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

void ResetClient::connect()
{
  // Persistent: one connection for every episode's reset instead of a master look-up and a
  // connection each (reset makes a new one if the simulator went away).
  client_ = nh_.serviceClient<wallfollow_rl::Reset>(simulatorService("reset"), true);
}

bool ResetClient::reset(StartSelector* starts, int episode, ros::Time* stamp)
{
  wallfollow_rl::Reset srv;
  if (starts)
  {
    srv.request.start = starts->startFor(episode);
  }
  else
  {
    srv.request.random = true;
  }
  if (!client_.isValid())
  {
    connect();
  }
  if (!client_.call(srv) || !srv.response.success)
  {
    if (!client_.isValid())
    {
      connect();
    }
    WF_ERROR_WALL_THROTTLE(5.0, kLog,
                           "reset of the simulator failed: " << (srv.response.message.empty() ? std::string("no answer")
                                                                                              : srv.response.message));
    return false;
  }
  *stamp = srv.response.stamp;
  return true;
}

}  // namespace wallfollow_rl
