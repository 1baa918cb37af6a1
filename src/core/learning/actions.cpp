#include "wallfollow_rl/actions.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
const std::array<std::string, kNumActions> kNames = { "hard_left", "slight_left", "straight", "slight_right",
                                                      "hard_right" };
constexpr std::array<double, kNumActions> kAngular = { M_PI / 2.0, M_PI / 4.0, 0.0, -M_PI / 4.0, -M_PI / 2.0 };

void checkAction(int a)
{
  if (a < 0 || a >= kNumActions)
  {
    throw std::out_of_range("action index " + std::to_string(a) + " is not in [0, 5)");
  }
}
}  // namespace

std::string actionSpeedProblem(const ActionConfig& c)
{
  std::ostringstream why;
  if (!(c.linear_speed > 0.0 && c.linear_speed <= kMaxLinearSpeed))
  {
    why << "'linear_speed' must be in (0, " << kMaxLinearSpeed << "] m/s (the robot's limit), got " << c.linear_speed;
    return why.str();
  }
  for (int a = 0; a < kNumActions; ++a)
  {
    const double w = c.angular[static_cast<std::size_t>(a)];
    if (!(std::abs(w) <= kMaxAngularSpeed))
    {
      why << "'actions." << kNames[static_cast<std::size_t>(a)] << "' must be within +-" << kMaxAngularSpeed
          << " rad/s (the robot's limit), got " << w;
      return why.str();
    }
  }
  return std::string();
}

const std::string& actionName(int a)
{
  checkAction(a);
  return kNames[static_cast<std::size_t>(a)];
}

const std::array<std::string, kNumActions>& actionNames()
{
  return kNames;
}

int actionFromName(const std::string& name)
{
  for (int a = 0; a < kNumActions; ++a)
  {
    if (kNames[static_cast<std::size_t>(a)] == name)
    {
      return a;
    }
  }
  return -1;
}

double actionAngular(int a)
{
  checkAction(a);
  return kAngular[static_cast<std::size_t>(a)];
}

bool isHardTurn(int a)
{
  return a == kHardLeft || a == kHardRight;
}

}  // namespace wallfollow_rl
