// rostest node: checks the ROS contract of the real simulator node (topics, services, the lockstep
// protocol). Expects a lockstep simulator without noise in namespace ~exact_ns (default: global)
// and, when ~twins is true, two lockstep simulators with noise and equal seeds in /twin_a, /twin_b.
#include <gtest/gtest.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <sys/wait.h>
#include <utility>

#include "brute_force_ray.hpp"
#include "sim_client.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kMount = 0.064;          // m: base_scan behind base_footprint
constexpr double kFloatRange = 1e-5;      // m: a float reading of an exact distance below 3.5 m
constexpr double kContactTravel = 0.005;  // m: a contact is found within one substep of travel
constexpr double kNoScanWait = 0.3;       // s: how long a paused simulator must stay silent

bool g_lockstep = true;
bool g_twins = false;
bool g_burger = false;  // a Burger (model:=burger, frame_prefix burger/) in /burger
std::string g_exact_ns;
std::unique_ptr<SimClient> g_sim;

World paperWorld()
{
  std::string dir;
  ros::param::get("~worlds_dir", dir);
  return loadWorld(dir + "/paper.yaml");
}

TEST(SimulatorContract, ScanMetadataIsTheLds01)
{
  const auto scan = g_sim->lastScan();
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->header.frame_id, "base_scan");
  EXPECT_EQ(scan->ranges.size(), 360U);
  EXPECT_EQ(scan->angle_min, 0.0F);
  EXPECT_EQ(scan->angle_increment, static_cast<float>(M_PI / 180.0));
  EXPECT_EQ(scan->angle_max, static_cast<float>(359.0 * M_PI / 180.0));
  EXPECT_EQ(scan->range_min, 0.12F);
  EXPECT_EQ(scan->range_max, 3.5F);
  EXPECT_FLOAT_EQ(scan->scan_time, 0.1F);
  EXPECT_TRUE(scan->intensities.empty());
}

TEST(SimulatorContract, OdomTfAndClock)
{
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(waitUntil([] { return g_sim->odom_ && g_sim->clock_; }));
  EXPECT_EQ(g_sim->odom_->header.frame_id, "odom");
  EXPECT_EQ(g_sim->odom_->child_frame_id, "base_footprint");
  // /tf is not latched: a waiting lockstep simulator must be stepped to publish it again.
  ASSERT_TRUE(waitUntil([&] {
    const bool can = buffer.canTransform("odom", "base_scan", ros::Time(0));
    if (!can && g_lockstep)
      g_sim->step(0.0, 0.0);
    return can;
  }));
  const auto mount = buffer.lookupTransform("base_footprint", "base_scan", ros::Time(0));
  EXPECT_DOUBLE_EQ(mount.transform.translation.x, -kMount);
  EXPECT_DOUBLE_EQ(mount.transform.translation.z, 0.132);
  ASSERT_TRUE(waitUntil([&] { return buffer.canTransform("map", "base_footprint", ros::Time(0)); }));
}

TEST(SimulatorContract, RangesMatchTheGeometryAfterAReset)
{
  if (!g_lockstep)
    GTEST_SKIP() << "needs the noiseless lockstep simulator";
  const World world = paperWorld();
  struct Case
  {
    double x, y, yaw;
    std::vector<std::pair<int, double>> hand;  // beam, hand-computed distance
  };
  const std::vector<Case> cases = {
    { 1.0, 0.5, 0.0, { { 0, 3.0 - (1.0 - kMount) }, { 90, 2.975 - 0.5 }, { 180, 1.0 - kMount }, { 270, 0.5 } } },
    { 7.5, 4.6, M_PI / 2, { { 0, 6.0 - (4.6 - kMount) }, { 90, 0.5 }, { 270, 0.5 } } },
  };
  for (const Case& c : cases)
  {
    const auto res = g_sim->reset("", false, c.x, c.y, c.yaw);
    ASSERT_TRUE(res.success) << res.message;
    const auto scan = g_sim->scanAt(res.stamp);
    ASSERT_TRUE(scan) << "no scan stamped " << res.stamp;
    for (const auto& h : c.hand)
      EXPECT_NEAR(scan->ranges[h.first], h.second, kFloatRange) << "beam " << h.first;
    const double ox = c.x - kMount * std::cos(c.yaw);
    const double oy = c.y - kMount * std::sin(c.yaw);
    for (std::size_t i = 0; i < 360; ++i)
    {
      const double d = bruteForceRange(world, ox, oy, c.yaw + static_cast<double>(i) * M_PI / 180.0);
      if (d >= 0.12 && d <= 3.5)
        EXPECT_NEAR(scan->ranges[i], d, kFloatRange) << "beam " << i;
      else
        EXPECT_EQ(scan->ranges[i], 0.0F) << "beam " << i;
    }
    const auto truth = g_sim->truthAt(res.stamp);
    ASSERT_TRUE(truth);
    EXPECT_DOUBLE_EQ(truth->pose.pose.position.x, c.x);
    EXPECT_EQ(truth->header.frame_id, "map");
  }
}

TEST(SimulatorContract, DrivingIntoAWallReportsACollision)
{
  const auto res = g_sim->reset("", false, 7.3, 3.0, 0.0);  // 0.623 m from the east wall's face
  ASSERT_TRUE(res.success) << res.message;
  ASSERT_TRUE(g_sim->scanAt(res.stamp));
  g_sim->collisions_.clear();
  if (g_lockstep)
  {
    for (int i = 0; i < 60 && g_sim->collisions_.empty(); ++i)
      ASSERT_TRUE(g_sim->step(0.26, 0.0));
  }
  else
  {
    ASSERT_TRUE(waitUntil([] {
      g_sim->publish(0.26, 0.0);
      return !g_sim->collisions_.empty();
    }));
  }
  ASSERT_TRUE(waitUntil([] { return !g_sim->collisions_.empty(); }));
  const auto& c = *g_sim->collisions_.front();
  EXPECT_EQ(c.wall, "east");
  EXPECT_EQ(c.header.frame_id, "map");
  EXPECT_NEAR(c.contact.x, 8.0, kContactTravel);
  EXPECT_NEAR(c.pose.x + 0.077, 8.0, kContactTravel);
  EXPECT_GT(c.header.stamp, res.stamp);
  if (g_lockstep)
  {
    // Stopped: with no motion commanded the pose stays where the contact left it.
    const auto scan = g_sim->step(0.0, 0.0);
    ASSERT_TRUE(scan);
    const auto truth = g_sim->truthAt(scan->header.stamp);
    ASSERT_TRUE(truth);
    EXPECT_NEAR(truth->pose.pose.position.x, c.pose.x, kContactTravel);
  }
}

TEST(SimulatorContract, ResetVariants)
{
  const auto named = g_sim->reset("north", false);
  ASSERT_TRUE(named.success) << named.message;
  EXPECT_EQ(named.start, "north");
  EXPECT_DOUBLE_EQ(named.pose.x, 3.5);
  EXPECT_TRUE(g_sim->scanAt(named.stamp));
  const auto random = g_sim->reset("", true);
  ASSERT_TRUE(random.success) << random.message;
  EXPECT_NE(paperWorld().findStart(random.start), nullptr);
  EXPECT_GT(random.stamp, named.stamp);
  EXPECT_FALSE(g_sim->reset("nowhere", false).success);
  EXPECT_FALSE(g_sim->reset("", false, 4.0, 0.5, 0.0).success);  // inside the block
}

TEST(SimulatorContract, ResetRefusesABadPoseNamingWhy)
{
  const auto far = g_sim->reset("", false, 1e300, 1e300, 0.0);
  EXPECT_FALSE(far.success);
  EXPECT_EQ(far.message, "pose (1e+300, 1e+300, 0) is outside the world's coordinate range +-1000 m");
  const auto nan = g_sim->reset("", false, 1.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_FALSE(nan.success);
  EXPECT_NE(nan.message.find("is not finite"), std::string::npos) << nan.message;
  // The simulator is unharmed: the next good reset works.
  const auto good = g_sim->reset("south", false);
  ASSERT_TRUE(good.success) << good.message;
  EXPECT_TRUE(g_sim->scanAt(good.stamp));
}

TEST(SimulatorContract, ResetRefusesAPoseWhoseFootprintOverlapsAWall)
{
  // The centre is clear of every wall, but the footprint (0.077 m ahead, 0.155 m to each side)
  // is not: the nose crosses the east wall's face at x = 8, or a side covers the thin wall
  // (y in [2.975, 3.025]).
  const std::string footprint = "(x from -0.205 to 0.077 m, y within +-0.155 m of the pose) overlaps wall ";
  const auto nose = g_sim->reset("", false, 7.95, 3.0, 0.0);
  EXPECT_FALSE(nose.success);
  EXPECT_EQ(nose.message, "the robot's footprint at (7.95, 3, 0) " + footprint + "'east'");
  const auto side = g_sim->reset("", false, 1.0, 3.1, 0.0);
  EXPECT_FALSE(side.success);
  EXPECT_EQ(side.message, "the robot's footprint at (1, 3.1, 0) " + footprint + "'thin_wall'");
  // Just clear of the thin wall: accepted.
  const auto clear = g_sim->reset("", false, 1.0, 3.185, 0.0);
  EXPECT_TRUE(clear.success) << clear.message;
}

TEST(SimulatorContract, TheServicesAreTheSimulatorsOwn)
{
  for (const char* name : { "reset", "pause", "resume" })
  {
    EXPECT_TRUE(ros::service::exists(g_exact_ns + "/simulator/" + name, false)) << name;
    EXPECT_FALSE(ros::service::exists(g_exact_ns + "/" + name, false)) << name << " still beside the topics";
  }
}

// base_link comes from urdf/waffle_pi.urdf through robot_state_publisher (sim.launch), base_scan
// from the simulator at the Waffle Pi's mount.
TEST(SimulatorContract, TheWafflePiHasABaseLinkAndItsScannerMount)
{
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::string description;
  EXPECT_TRUE(ros::param::get("/robot_description", description));
  EXPECT_NE(description.find("<robot name=\"waffle_pi\">"), std::string::npos);
  geometry_msgs::TransformStamped link, scan;
  ASSERT_TRUE(waitUntil([&] {
    try
    {
      link = buffer.lookupTransform("base_footprint", "base_link", ros::Time(0));
      scan = buffer.lookupTransform("base_footprint", "base_scan", ros::Time(0));
      return true;
    }
    catch (const tf2::TransformException&)
    {
      return false;
    }
  }));
  EXPECT_DOUBLE_EQ(link.transform.translation.z, 0.010);
  EXPECT_DOUBLE_EQ(scan.transform.translation.x, -kMount);
  EXPECT_DOUBLE_EQ(scan.transform.translation.z, 0.132);
}

// model:=burger: the Burger's scanner mount, and its narrower footprint clears a pose the Waffle
// Pi's does not (ResetRefusesAPoseWhoseFootprintOverlapsAWall).
TEST(SimulatorContract, ABurgerHasItsOwnMountAndFootprint)
{
  if (!g_burger)
    GTEST_SKIP() << "no Burger launched";
  SimClient burger("/burger");
  ASSERT_TRUE(burger.ready());
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  geometry_msgs::TransformStamped scan;
  ASSERT_TRUE(waitUntil([&] {
    try
    {
      scan = buffer.lookupTransform("burger/base_footprint", "burger/base_scan", ros::Time(0));
      return true;
    }
    catch (const tf2::TransformException&)
    {
      return false;
    }
  }));
  EXPECT_DOUBLE_EQ(scan.transform.translation.x, -0.032);
  EXPECT_DOUBLE_EQ(scan.transform.translation.z, 0.182);
  // 0.089 m to the side: clear of the thin wall (y up to 3.025) from y = 3.114, where the Waffle Pi
  // still covers it.
  const auto side = burger.reset("", false, 1.0, 3.12, 0.0);
  EXPECT_TRUE(side.success) << side.message;
  const auto nose = burger.reset("", false, 7.95, 3.0, 0.0);
  EXPECT_TRUE(nose.success) << nose.message;  // 0.037 m ahead: clear of x = 8
  const auto closer = burger.reset("", false, 7.97, 3.0, 0.0);
  EXPECT_FALSE(closer.success);
  EXPECT_NE(closer.message.find("(x from -0.101 to 0.037 m, y within +-0.089 m of the pose) overlaps wall 'east'"),
            std::string::npos)
      << closer.message;
}

TEST(SimulatorContract, PauseHoldsLockstepUntilResume)
{
  if (!g_lockstep)
    GTEST_SKIP() << "lockstep only";
  const auto res = g_sim->reset("south", false);
  ASSERT_TRUE(g_sim->scanAt(res.stamp));
  ASSERT_TRUE(g_sim->pause());
  g_sim->publish(0.2, 0.0);
  const ros::Time next = res.stamp + ros::Duration(0.1);
  EXPECT_FALSE(g_sim->scanAt(next, kNoScanWait)) << "a paused simulator advanced";
  ASSERT_TRUE(g_sim->resume());
  EXPECT_TRUE(g_sim->scanAt(next)) << "the command given while paused was not applied after resume";
}

TEST(SimulatorContract, LockstepTwinsAreBitIdentical)
{
  if (!g_twins)
    GTEST_SKIP() << "no twins launched";
  SimClient a("/twin_a");
  SimClient b("/twin_b");
  ASSERT_TRUE(a.ready() && b.ready());
  std::vector<float> ranges[2];
  std::vector<double> poses[2];
  SimClient* sims[2] = { &a, &b };
  for (int k = 0; k < 2; ++k)
  {
    SimClient& s = *sims[k];
    const auto res = s.reset("south", false);
    ASSERT_TRUE(res.success);
    ASSERT_TRUE(s.scanAt(res.stamp));
    for (int i = 0; i < 150; ++i)
    {
      const auto scan = s.step(0.22, 1.3 * std::sin(0.13 * i));
      ASSERT_TRUE(scan) << "twin " << k << " step " << i;
      const auto truth = s.truthAt(scan->header.stamp);
      ASSERT_TRUE(truth);
      ranges[k].insert(ranges[k].end(), scan->ranges.begin(), scan->ranges.end());
      poses[k].insert(poses[k].end(), { truth->pose.pose.position.x, truth->pose.pose.position.y,
                                        truth->pose.pose.orientation.z, scan->header.stamp.toSec() });
    }
  }
  // Each twin's /clock is remapped into its namespace.
  EXPECT_TRUE(waitUntil([&] { return a.clock_ && b.clock_ && a.clock_->clock == b.clock_->clock; }));
  ASSERT_EQ(ranges[0].size(), ranges[1].size());
  EXPECT_EQ(std::memcmp(ranges[0].data(), ranges[1].data(), ranges[0].size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(poses[0].data(), poses[1].data(), poses[0].size() * sizeof(double)), 0);
  // Noise is on: consecutive scans from a standing start are not all the same.
  EXPECT_NE(std::memcmp(ranges[0].data(), ranges[0].data() + 360, 360 * sizeof(float)), 0);
}

TEST(SimulatorContract, BadWorldFileExitsNonZeroNamingFileAndField)
{
  std::string bad;
  ros::param::get("~bad_world", bad);
  const std::string cmd =
      std::string(SIMULATOR_EXE) + " __name:=bad_world_sim __ns:=/bad_world_test _world:=" + bad + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe))
    output += buf;
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_NE(WEXITSTATUS(status), 0) << output;
  EXPECT_NE(output.find(bad + ": walls[3].thickness: must be > 0"), std::string::npos) << output;
}

TEST(SimulatorContract, AStartWhoseFootprintOverlapsAWallExitsNonZeroNamingTheStart)
{
  std::string bad;
  ASSERT_TRUE(ros::param::get("~footprint_world", bad)) << "the .test file sets no ~footprint_world";
  // A simulator that accepted the world would run until killed: the timeout turns that into a failure.
  const std::string cmd = "timeout 60 " + std::string(SIMULATOR_EXE) +
                          " __name:=footprint_world_sim __ns:=/footprint_world_test _world:=" + bad + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe))
    output += buf;
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_NE(WEXITSTATUS(status), 0) << output;
  EXPECT_NE(output.find(bad + ": starts[1].pose: the robot's footprint there"), std::string::npos) << output;
  EXPECT_NE(output.find("overlaps wall 'thin'"), std::string::npos) << output;
}

TEST(SimulatorContract, BadSimToRealParametersExitNonZeroNamingTheParameter)
{
  const std::pair<const char*, const char*> bad[] = {
    { "_latency:=2.0", "parameter /bad_param_test/bad_param_sim/latency: must be in [0, 1] s" },
    { "_dropout:=1.5", "parameter /bad_param_test/bad_param_sim/dropout: must be a share in [0, 1]" },
    { "_randomise_latency:=0.2,0.1", "/bad_param_test/bad_param_sim/randomise_latency: '0.2,0.1' needs finite MIN <= MAX" },
    { "_randomise_scan_rate:=0,10", "parameter /bad_param_test/bad_param_sim/randomise_scan_rate: [0, 10] must lie within (0, 1000]" },
    { "_randomise_accel_limits:=1.5", "parameter /bad_param_test/bad_param_sim/randomise_accel_limits: the chance" },
  };
  for (const auto& b : bad)
  {
    // A node's command-line parameters outlive it: each case clears the last one's first.
    ros::param::del("/bad_param_test/bad_param_sim");
    const std::string cmd = "timeout 60 " + std::string(SIMULATOR_EXE) +
                            " __name:=bad_param_sim __ns:=/bad_param_test " + b.first + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe))
      output += buf;
    const int status = pclose(pipe);
    ASSERT_TRUE(WIFEXITED(status)) << output;
    EXPECT_EQ(WEXITSTATUS(status), 1) << b.first << "\n" << output;
    EXPECT_NE(output.find(b.second), std::string::npos) << b.first << "\n" << output;
  }
}

}  // namespace
}  // namespace wallfollow_rl

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "simulator_contract_test");
  ros::NodeHandle pnh("~");
  pnh.param("lockstep", wallfollow_rl::g_lockstep, true);
  pnh.param("twins", wallfollow_rl::g_twins, false);
  pnh.param("burger", wallfollow_rl::g_burger, false);
  pnh.param("exact_ns", wallfollow_rl::g_exact_ns, std::string());
  wallfollow_rl::g_sim = std::make_unique<wallfollow_rl::SimClient>(wallfollow_rl::g_exact_ns);
  if (!wallfollow_rl::g_sim->ready())
  {
    ADD_FAILURE() << "simulator not ready";
  }
  const int rc = RUN_ALL_TESTS();
  wallfollow_rl::g_sim.reset();
  return rc;
}
