// The TurtleBot3 models (turtlebot3_models.hpp). Figures from ROBOTIS's TurtleBot3 e-Manual
// (specifications: size, weight, maximum velocities, wheel separation and radius) and the
// navigation footprints ROBOTIS publishes; the Burger's scanner sits 32 mm behind the wheel axle,
// 0.182 m above the ground.
#include "wallfollow_rl/turtlebot3_models.hpp"

namespace wallfollow_rl
{
namespace
{
TurtleBot3Model burger()
{
  TurtleBot3Model m;
  m.name = "burger";
  // 138 mm long (the body, centred 32 mm behind the axle) and 178 mm wide (across the wheels).
  m.robot.footprint_x_min = -0.101;
  m.robot.footprint_x_max = 0.037;
  m.robot.footprint_half_width = 0.089;
  m.robot.height = 0.143;
  m.robot.mass = 1.0;
  m.robot.wheel_separation = 0.160;
  m.robot.wheel_radius = 0.033;
  m.robot.max_linear = 0.22;
  m.robot.max_angular = 2.84;
  m.robot.scan_mount = Pose2D{ -0.032, 0.0, 0.0 };
  m.scan_height = 0.182;
  return m;
}

TurtleBot3Model wafflePi()
{
  TurtleBot3Model m;
  m.name = "waffle_pi";  // RobotConfig's defaults are the Waffle Pi's
  m.scan_height = 0.132;
  return m;
}

const std::vector<TurtleBot3Model>& models()
{
  static const std::vector<TurtleBot3Model> all{ burger(), wafflePi() };
  return all;
}
}  // namespace

const TurtleBot3Model* findTurtleBot3Model(const std::string& name)
{
  for (const TurtleBot3Model& m : models())
  {
    if (m.name == name)
    {
      return &m;
    }
  }
  return nullptr;
}

std::string turtleBot3ModelNames()
{
  std::string names;
  for (const TurtleBot3Model& m : models())
  {
    names += (names.empty() ? "" : ", ") + m.name;
  }
  return names;
}

}  // namespace wallfollow_rl
