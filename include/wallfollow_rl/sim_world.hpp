// The simulated world: the TurtleBot3 Waffle Pi as an ODE rigid body driven by a differential-drive
// command, walls as static ODE boxes and circles as static upright ODE cylinders, contacts from ODE's
// collision detection (dCollide on the static geoms a uniform grid finds near the robot), and the
// LDS-01 scan.
// ROS-free and clock-free: time only moves through step() and advanceTime(). Same inputs give
// bit-identical outputs.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "wallfollow_rl/gaussian.hpp"
#include "wallfollow_rl/lds_model.hpp"
#include "wallfollow_rl/pose2d.hpp"
#include "wallfollow_rl/ray_caster.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

struct RobotConfig
{
  // Navigation footprint relative to base_footprint (m).
  double footprint_x_min = -0.205;
  double footprint_x_max = 0.077;
  double footprint_half_width = 0.155;
  double height = 0.141;                  // m
  double mass = 1.8;                      // kg
  double wheel_separation = 0.287;        // m
  double wheel_radius = 0.033;            // m
  double max_linear = 0.26;               // m/s
  double max_angular = 1.82;              // rad/s
  // Acceleration limits (SimConfig::accel_limits): ROBOTIS's navigation parameters for the Waffle Pi,
  // acc_lim_x and acc_lim_theta (docs/real_robot.md says where from).
  double max_linear_accel = 2.5;   // m/s^2
  double max_angular_accel = 3.2;  // rad/s^2
  Pose2D scan_mount{ -0.064, 0.0, 0.0 };  // base_scan in base_footprint (its z, 0.132 m, is the adapter's)
};

struct SimConfig
{
  RobotConfig robot;
  LdsConfig lds;
  BeamLayout beams;
  double max_substep = 0.01;        // s: step() is split into substeps no longer than this
  double cmd_timeout = 0.5;         // s: an older command stops the robot; <= 0 disables
  double odom_noise_linear = 0.0;   // relative std. dev. of each odometry translation increment
  double odom_noise_angular = 0.0;  // relative std. dev. of each odometry rotation increment
  std::uint64_t seed = 1;           // random starts and odometry noise (the scan has lds.seed)
  // Sim-to-real (docs/real_robot.md); the defaults are the ideal robot. Beam dropouts: lds.dropout.
  double latency = 0.0;       // s from a command's stamp until the wheels act on it, in [0, kMaxLatency]
  bool accel_limits = false;  // the wheel speeds ramp to a command at most at the robot's max_*_accel
};

constexpr double kMaxLatency = 1.0;  // s

// What may change between episodes (domain randomisation, sim_randomisation.hpp).
struct SimConditions
{
  double max_substep = 0.01;  // s
  double latency = 0.0;       // s
  bool accel_limits = false;
  double dropout = 0.0;  // share of beams
};

struct Velocity2D
{
  double linear = 0.0;   // m/s along the robot's heading
  double angular = 0.0;  // rad/s, positive = left
};

struct CollisionEvent
{
  double time = 0.0;         // s of simulated time when the contact began
  std::int64_t time_ns = 0;  // the same in ns (exact)
  Pose2D pose;               // base_footprint in the world frame
  Vec2 contact;              // a contact point in the world frame
  std::string wall;
};

class SimWorld
{
public:
  // Throws WorldError naming the world's source and the field when a wall or a circle reaches outside
  // +-kMaxWorldCoordinate, a circle's radius is not > 0, or a start is not a valid reset pose
  // (poseProblem), and
  // std::invalid_argument for a bad config.
  SimWorld(const World& world, SimConfig config);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // Places the robot at rest, drops the command, zeroes odometry there and forgets contacts.
  // Throws std::invalid_argument, changing nothing, for a pose that is not finite or lies outside
  // +-kMaxWorldCoordinate. A footprint placed overlapping a wall (or circle) is in contact at once and is a
  // collision of the first substep after the reset (the robot stops, as at any new contact), so a
  // caller that drops the collisions found before its first step still sees it.
  void reset(const Pose2D& pose);
  // One of the world's starts, drawn with the seeded generator.
  const Start& randomStart();
  // Clamped to the robot's limits. The command takes effect at `stamp` + latency (s, simulated; a
  // step applies it at that instant, splitting a substep if need be), which starts its timeout.
  // Returns false, changing nothing, when v or w is NaN or infinite.
  bool setCommand(double linear, double angular, double stamp);
  void step(double dt);
  // Moves the clock without physics (used by a reset in lockstep).
  void advanceTime(double dt);
  // Changes the conditions (for the next episode: call before reset()). Throws std::invalid_argument,
  // changing nothing, for a substep <= 0, a latency outside [0, kMaxLatency] or a dropout outside [0, 1].
  void setConditions(const SimConditions& conditions);
  SimConditions conditions() const;

  double time() const
  {
    return static_cast<double>(time_ns_) * 1e-9;
  }
  std::int64_t timeNs() const
  {
    return time_ns_;
  }
  Pose2D pose() const;
  Velocity2D velocity() const;
  Pose2D odomPose() const
  {
    return odom_pose_;
  }
  Velocity2D odomVelocity() const
  {
    return odom_velocity_;
  }
  // The command the wheels act on now (one still in flight, latency, is not).
  Velocity2D command() const
  {
    return command_;
  }
  bool inContact() const
  {
    return !touching_.empty();
  }
  // Pose of base_scan in the world frame.
  Pose2D scanPose() const;
  // Exact distances along every beam (m, +inf for no hit), and the LDS-01 readings of them.
  void exactRanges(std::vector<double>& distances) const;
  void scan(std::vector<float>& readings);
  // Collision events since the last call, in time order.
  std::vector<CollisionEvent> takeCollisions();
  // True when the footprint at `pose` would overlap no wall and no circle.
  bool poseIsFree(const Pose2D& pose) const;
  // "" when the robot may be placed at `pose` (finite, x and y within +-kMaxWorldCoordinate, the
  // whole footprint clear of every wall and circle); otherwise why not, naming the value or the wall.
  std::string poseProblem(const Pose2D& pose) const;

  const World& world() const
  {
    return world_;
  }
  const SimConfig& config() const
  {
    return config_;
  }

private:
  struct Ode;

  struct PendingCommand
  {
    std::int64_t due_ns;
    Velocity2D command;
  };

  void substep(double dt, std::int64_t end_ns);
  void applyDueCommands();
  // The wheels' speeds after one substep of `dt` towards `target` (acceleration limits).
  Velocity2D ramp(const Velocity2D& target, double dt) const;
  void detectContacts(std::int64_t now_ns);
  void keepPlanar();
  void integrateOdometry(const Pose2D& before, const Pose2D& after, double dt);
  // Index of a wall the footprint at `pose` would overlap, or -1 (see nameOf).
  int firstOverlap(const Pose2D& pose) const;
  // The name of wall `index`: world().walls[index], or world().circles[index - walls.size()].
  const std::string& nameOf(int index) const;
  // The world's file (or its name) for error messages.
  std::string label() const;

  World world_;
  SimConfig config_;
  RayCaster caster_;
  LdsModel lds_;
  Gaussian rng_;
  std::unique_ptr<Ode> ode_;
  std::int64_t time_ns_ = 0;
  Velocity2D command_;
  bool command_active_ = false;
  double command_stamp_ = 0.0;
  std::deque<PendingCommand> in_flight_;  // latency: sent, not yet acting, in order of due time
  Velocity2D wheels_;                      // the speeds the wheels drive at (acceleration limits)
  Pose2D odom_pose_;
  Velocity2D odom_velocity_;
  std::vector<int> touching_;  // wall indices (nameOf) in contact after the last substep
  std::vector<CollisionEvent> collisions_;
  std::vector<CollisionEvent> begun_inside_;  // contacts found by reset(), reported at the next substep
  std::vector<double> distances_;
};

}  // namespace wallfollow_rl
