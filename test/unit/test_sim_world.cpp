#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "wallfollow_rl/sim_world.hpp"
#include "wall_box.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kExact = 1e-9;
constexpr double kPeriod = 0.1;
// ODE integrates the pose with explicit Euler per 10 ms substep; over a few seconds of arc that
// leaves well under a millimetre.
constexpr double kArcTolerance = 1e-3;
// A contact is found at the end of the substep that made it: at 0.26 m/s, within 2.6 mm of travel.
constexpr double kContactTravel = 0.003;


// A 10 x 10 m room with inner faces on x, y = 0 and 10.
World room()
{
  World w;
  w.name = "room";
  w.walls = { box("south", 5.0, -0.05, 10.2, 0.1), box("north", 5.0, 10.05, 10.2, 0.1),
              box("west", -0.05, 5.0, 0.1, 10.2), box("east", 10.05, 5.0, 0.1, 10.2) };
  w.starts = { { "centre", { 5.0, 5.0, 0.0 } }, { "left", { 2.0, 5.0, M_PI } }, { "up", { 5.0, 8.0, M_PI / 2 } } };
  return w;
}

SimConfig quiet()
{
  SimConfig c;
  c.lds.noise = false;
  return c;
}

void drive(SimWorld& sim, double v, double w, double seconds)
{
  const int periods = static_cast<int>(std::lround(seconds / kPeriod));
  for (int i = 0; i < periods; ++i)
  {
    sim.setCommand(v, w, sim.time());
    sim.step(kPeriod);
  }
}

TEST(SimWorld, StartsAtTheFirstStartAtRest)
{
  SimWorld sim(room(), quiet());
  EXPECT_DOUBLE_EQ(sim.pose().x, 5.0);
  EXPECT_DOUBLE_EQ(sim.pose().y, 5.0);
  EXPECT_DOUBLE_EQ(sim.time(), 0.0);
  sim.step(1.0);
  EXPECT_DOUBLE_EQ(sim.pose().x, 5.0);
  EXPECT_EQ(sim.timeNs(), 1000000000);
}

TEST(SimWorld, DrivesStraightAndTurnsOnTheSpot)
{
  SimWorld sim(room(), quiet());
  drive(sim, 0.2, 0.0, 2.0);
  EXPECT_NEAR(sim.pose().x, 5.4, kExact);
  EXPECT_NEAR(sim.pose().y, 5.0, kExact);
  EXPECT_NEAR(sim.velocity().linear, 0.2, kExact);
  drive(sim, 0.0, 0.5, 2.0);
  EXPECT_NEAR(sim.pose().yaw, 1.0, kExact);
  EXPECT_NEAR(sim.pose().x, 5.4, kExact);
  EXPECT_NEAR(sim.velocity().angular, 0.5, kExact);
}

TEST(SimWorld, FollowsTheDifferentialDriveArc)
{
  SimWorld sim(room(), quiet());
  const double v = 0.2;
  const double w = 0.5;
  const double t = 3.0;
  drive(sim, v, w, t);
  const double radius = v / w;
  EXPECT_NEAR(sim.pose().x, 5.0 + radius * std::sin(w * t), kArcTolerance);
  EXPECT_NEAR(sim.pose().y, 5.0 + radius * (1.0 - std::cos(w * t)), kArcTolerance);
  EXPECT_NEAR(sim.pose().yaw, w * t, kExact);
}

TEST(SimWorld, ClampsCommandsAndIgnoresNonFinite)
{
  SimWorld sim(room(), quiet());
  EXPECT_TRUE(sim.setCommand(1.0, -5.0, 0.0));
  EXPECT_DOUBLE_EQ(sim.command().linear, 0.26);
  EXPECT_DOUBLE_EQ(sim.command().angular, -1.82);
  EXPECT_FALSE(sim.setCommand(std::nan(""), 0.0, 0.0));
  EXPECT_FALSE(sim.setCommand(0.1, INFINITY, 0.0));
  EXPECT_DOUBLE_EQ(sim.command().linear, 0.26);  // unchanged
  sim.setCommand(-1.0, 0.0, sim.time());
  sim.step(0.4);
  EXPECT_NEAR(sim.pose().x, 5.0 - 0.26 * 0.4, kExact);
}

TEST(SimWorld, StaleCommandStops)
{
  SimConfig c = quiet();
  c.cmd_timeout = 0.5;
  SimWorld sim(room(), c);
  sim.setCommand(0.2, 0.0, 0.0);
  sim.step(2.0);
  // Moves for the 0.5 s of the timeout (the substep that crosses it still moves).
  EXPECT_NEAR(sim.pose().x, 5.0 + 0.2 * 0.51, kExact);
}

TEST(SimWorld, DrivingIntoAWallReportsOneCollisionAndStops)
{
  World w = room();
  w.starts = { { "near_east", { 9.0, 5.0, 0.0 } } };
  SimWorld sim(w, quiet());
  drive(sim, 0.26, 0.0, 5.0);
  const std::vector<CollisionEvent> events = sim.takeCollisions();
  ASSERT_EQ(events.size(), 1U);
  const CollisionEvent& e = events[0];
  EXPECT_EQ(e.wall, "east");
  // The front of the footprint (0.077 m ahead of base_footprint) reached x = 10.
  EXPECT_NEAR(e.pose.x + 0.077, 10.0, kContactTravel);
  EXPECT_NEAR(e.contact.x, 10.0, kContactTravel);
  EXPECT_NEAR(e.time, (10.0 - 0.077 - 9.0) / 0.26, kContactTravel / 0.26 + 0.01);
  EXPECT_EQ(e.time_ns, static_cast<std::int64_t>(std::llround(e.time * 1e9)));
  EXPECT_TRUE(sim.inContact());
  // The contact dropped the command: without a new one the robot stays put.
  const Pose2D stopped = sim.pose();
  sim.step(1.0);
  EXPECT_NEAR(sim.pose().x, stopped.x, kContactTravel);
  EXPECT_NEAR(sim.velocity().linear, 0.0, kContactTravel);
  EXPECT_TRUE(sim.takeCollisions().empty());
  // ODE's contact keeps it out of the wall while it keeps pushing.
  drive(sim, 0.26, 0.0, 2.0);
  EXPECT_LT(sim.pose().x + 0.077, 10.0 + kContactTravel);
  EXPECT_TRUE(sim.takeCollisions().empty());
  // Backing off ends the contact; a second approach is a new collision.
  drive(sim, -0.2, 0.0, 1.0);
  EXPECT_FALSE(sim.inContact());
  drive(sim, 0.2, 0.0, 2.0);
  EXPECT_EQ(sim.takeCollisions().size(), 1U);
}

TEST(SimWorld, DrivingAlongAWallIsNoCollision)
{
  World w = room();
  w.starts = { { "along_south", { 1.0, 0.3, 0.0 } } };
  SimWorld sim(w, quiet());
  drive(sim, 0.26, 0.0, 20.0);
  EXPECT_TRUE(sim.takeCollisions().empty());
  EXPECT_FALSE(sim.inContact());
}

TEST(SimWorld, ScanSeesTheRoomFromTheMount)
{
  SimWorld sim(room(), quiet());
  sim.reset({ 2.0, 5.0, 0.0 });
  const Pose2D scan = sim.scanPose();
  EXPECT_NEAR(scan.x, 2.0 - 0.064, kExact);
  std::vector<double> exact;
  sim.exactRanges(exact);
  EXPECT_NEAR(exact[180], 2.0 - 0.064, kExact);
  EXPECT_NEAR(exact[90], 5.0, kExact);
  std::vector<float> readings;
  sim.scan(readings);
  ASSERT_EQ(readings.size(), 360U);
  EXPECT_EQ(readings[180], static_cast<float>(exact[180]));
  EXPECT_EQ(readings[0], 0.0F);  // 8.064 m ahead: beyond 3.5 m, no return
  sim.reset({ 2.0, 5.0, M_PI / 2 });
  sim.exactRanges(exact);
  EXPECT_NEAR(exact[0], 5.064, kExact);  // the mount sits 0.064 m behind, i.e. south
  EXPECT_NEAR(exact[90], 2.0, kExact);   // left of a robot facing north is west
}

TEST(SimWorld, ResetClearsMotionOdometryAndContacts)
{
  SimWorld sim(room(), quiet());
  drive(sim, 0.2, 0.3, 2.0);
  EXPECT_GT(std::hypot(sim.odomPose().x, sim.odomPose().y), 0.3);
  sim.reset({ 3.0, 3.0, 1.0 });
  EXPECT_DOUBLE_EQ(sim.odomPose().x, 0.0);
  EXPECT_DOUBLE_EQ(sim.command().linear, 0.0);
  sim.step(1.0);
  EXPECT_NEAR(sim.pose().x, 3.0, kExact);
  EXPECT_NEAR(sim.pose().yaw, 1.0, kExact);
  const double before = sim.time();
  sim.advanceTime(kPeriod);
  EXPECT_NEAR(sim.time() - before, kPeriod, kExact);
}

TEST(SimWorld, NoiselessOdometryIsTheTruthSinceReset)
{
  SimWorld sim(room(), quiet());
  sim.reset({ 5.0, 5.0, 0.0 });
  drive(sim, 0.2, 0.4, 3.0);
  EXPECT_NEAR(sim.odomPose().x, sim.pose().x - 5.0, kExact);
  EXPECT_NEAR(sim.odomPose().y, sim.pose().y - 5.0, kExact);
  EXPECT_NEAR(sim.odomPose().yaw, sim.pose().yaw, kExact);
  SimConfig noisy = quiet();
  noisy.odom_noise_linear = 0.05;
  SimWorld drift(room(), noisy);
  drive(drift, 0.2, 0.4, 3.0);
  EXPECT_GT(std::abs(drift.odomPose().x - (drift.pose().x - 5.0)), kExact);
}

TEST(SimWorld, PoseIsFreeAndRandomStartsAreSeeded)
{
  SimWorld sim(room(), quiet());
  EXPECT_TRUE(sim.poseIsFree({ 5.0, 5.0, 0.0 }));
  EXPECT_FALSE(sim.poseIsFree({ 9.95, 5.0, 0.0 }));
  EXPECT_FALSE(sim.poseIsFree({ 0.1, 5.0, 0.0 }));  // the rear overhangs 0.205 m
  SimWorld again(room(), quiet());
  std::vector<std::string> a, b;
  for (int i = 0; i < 20; ++i)
  {
    a.push_back(sim.randomStart().name);
    b.push_back(again.randomStart().name);
  }
  EXPECT_EQ(a, b);
  EXPECT_NE(std::count(a.begin(), a.end(), a.front()), 20);
}

// The error message of building a simulator for `w`, or "" when it builds.
std::string constructionError(const World& w)
{
  try
  {
    SimWorld sim(w, quiet());
  }
  catch (const WorldError& e)
  {
    return e.what();
  }
  return "";
}

TEST(SimWorld, AFootprintThatBeginsInsideAWallIsACollisionOnTheFirstStep)
{
  // A thin wall y in [1.975, 2.025] for x in [3, 7]; at (5, 2.1) the centre is clear of it but the
  // footprint (y within 0.155 m of the pose) covers it.
  World w = room();
  w.walls.push_back(box("thin", 5.0, 2.0, 4.0, 0.05));
  SimWorld sim(w, quiet());
  sim.reset({ 5.0, 2.1, 0.0 });
  EXPECT_TRUE(sim.inContact());
  // A trainer drops what the reset found before its first step.
  sim.takeCollisions();
  const std::int64_t reset_ns = sim.timeNs();
  sim.setCommand(0.26, 0.0, sim.time());
  sim.step(kPeriod);
  const std::vector<CollisionEvent> events = sim.takeCollisions();
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].wall, "thin");
  // Found at the end of the first 10 ms substep, where the contact stopped the robot.
  EXPECT_EQ(events[0].time_ns, reset_ns + 10000000);
  EXPECT_NEAR(events[0].pose.x, 5.0, kContactTravel);
  EXPECT_NEAR(sim.pose().x, 5.0, kContactTravel);
  EXPECT_DOUBLE_EQ(sim.command().linear, 0.0);
  // Reported once, as any contact: driving on in the same contact is no new collision.
  drive(sim, 0.26, 0.0, 1.0);
  EXPECT_TRUE(sim.takeCollisions().empty());
  // A free reset holds nothing back.
  sim.reset({ 5.0, 5.0, 0.0 });
  EXPECT_FALSE(sim.inContact());
  drive(sim, 0.26, 0.0, 1.0);
  EXPECT_TRUE(sim.takeCollisions().empty());
}

TEST(SimWorld, ResetRefusesPosesOutsideTheWorldRange)
{
  SimWorld sim(room(), quiet());
  sim.reset({ 2.0, 3.0, 0.5 });
  EXPECT_THROW(sim.reset({ 1e300, 1e300, 0.0 }), std::invalid_argument);
  EXPECT_THROW(sim.reset({ 1000.5, 0.0, 0.0 }), std::invalid_argument);
  EXPECT_THROW(sim.reset({ 0.0, std::nan(""), 0.0 }), std::invalid_argument);
  EXPECT_THROW(sim.reset({ 0.0, 0.0, INFINITY }), std::invalid_argument);
  // Nothing changed.
  EXPECT_DOUBLE_EQ(sim.pose().x, 2.0);
  EXPECT_DOUBLE_EQ(sim.pose().y, 3.0);
  EXPECT_EQ(sim.poseProblem({ 1e300, 1e300, 0.0 }),
            "pose (1e+300, 1e+300, 0) is outside the world's coordinate range +-1000 m");
  EXPECT_EQ(sim.poseProblem({ 0.0, std::nan(""), 0.0 }), "pose (0, nan, 0) is not finite");
  EXPECT_EQ(sim.poseProblem({ 9.95, 5.0, 0.0 }),
            "the robot's footprint at (9.95, 5, 0) (x from -0.205 to 0.077 m, y within +-0.155 m of the pose) overlaps "
            "wall 'east'");
  EXPECT_EQ(sim.poseProblem({ 5.0, 5.0, 0.0 }), "");
  // Far from every wall but inside the range: a valid place for the robot.
  EXPECT_EQ(sim.poseProblem({ -999.0, 999.0, 0.0 }), "");
}

TEST(SimWorld, RejectsAWorldWhoseStartOrWallIsNotPlaceable)
{
  World w = room();
  w.starts.push_back({ "nose_in_east", { 9.95, 5.0, 0.0 } });
  EXPECT_EQ(constructionError(w),
            "world 'room': starts[3].pose: the robot's footprint at (9.95, 5, 0) (x from -0.205 to 0.077 m, y within "
            "+-0.155 m of the pose) overlaps wall 'east'");
  w = room();
  w.source = "far.yaml";
  w.walls.push_back(box("far", 1e308, 0.0, 1.0, 1.0));
  EXPECT_EQ(constructionError(w),
            "far.yaml: walls[4]: reaches (1e+308, -0.5), outside the world's coordinate range +-1000 m");
  w = room();
  w.starts[1].pose.x = 1e300;
  EXPECT_EQ(constructionError(w),
            "world 'room': starts[1].pose: pose (1e+300, 5, 3.14159) is outside the world's coordinate range +-1000 m");
  EXPECT_EQ(constructionError(room()), "");
}

// The room with a pillar of radius 0.2 m at (7, 5), straight ahead of the centre start.
World roomWithPillar()
{
  World w = room();
  w.circles = { { "pillar", { 7.0, 5.0 }, 0.2 } };
  return w;
}

TEST(SimWorld, DrivingIntoAPillarCollidesAndNamesIt)
{
  SimWorld sim(roomWithPillar(), quiet());
  std::vector<double> exact;
  sim.exactRanges(exact);
  EXPECT_NEAR(exact[0], 6.8 - (5.0 - 0.064), kExact);  // the scanner sees the pillar's near side
  drive(sim, 0.26, 0.0, 10.0);
  const std::vector<CollisionEvent> events = sim.takeCollisions();
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].wall, "pillar");
  // The front of the footprint (0.077 m ahead) reached the pillar's near side, x = 6.8.
  EXPECT_NEAR(events[0].pose.x + 0.077, 6.8, kContactTravel);
  EXPECT_NEAR(events[0].contact.x, 6.8, kContactTravel);
  EXPECT_NEAR(events[0].contact.y, 5.0, kContactTravel);
  EXPECT_TRUE(sim.inContact());
  // The cylinder is solid: pushing on does not get the robot into it, and is no new collision.
  drive(sim, 0.26, 0.0, 2.0);
  EXPECT_LT(sim.pose().x + 0.077, 6.8 + kContactTravel);
  EXPECT_NEAR(sim.pose().y, 5.0, kContactTravel);
  EXPECT_TRUE(sim.takeCollisions().empty());
  drive(sim, -0.2, 0.0, 1.0);
  EXPECT_FALSE(sim.inContact());
}

TEST(SimWorld, GrazingAPillarWithTheSideIsACollision)
{
  // Passing the pillar 0.3 m to its side: the footprint's half width 0.155 + 0.2 > 0.3.
  World w = roomWithPillar();
  w.starts = { { "beside", { 5.0, 5.3, 0.0 } } };
  SimWorld sim(w, quiet());
  drive(sim, 0.26, 0.0, 10.0);
  // Re-commanded every period, the robot pushes on and is turned off the round flank, contact after
  // contact; the first is where the footprint's front-right corner (0.077, -0.155) meets the rim.
  const std::vector<CollisionEvent> events = sim.takeCollisions();
  ASSERT_GE(events.size(), 1U);
  EXPECT_EQ(events[0].wall, "pillar");
  const double corner_x = events[0].pose.x + 0.077;
  const double corner_y = events[0].pose.y - 0.155;
  EXPECT_NEAR(std::hypot(corner_x - 7.0, corner_y - 5.0), 0.2, kContactTravel);
  EXPECT_NEAR(events[0].contact.x, corner_x, kContactTravel);
  EXPECT_NEAR(events[0].contact.y, corner_y, kContactTravel);
  // 0.4 m to its side the robot passes by.
  w.starts = { { "clear", { 5.0, 5.4, 0.0 } } };
  SimWorld clear(w, quiet());
  drive(clear, 0.26, 0.0, 10.0);
  EXPECT_TRUE(clear.takeCollisions().empty());
  EXPECT_GT(clear.pose().x, 7.5);
}

TEST(SimWorld, PosesOverlappingACircleAreRefused)
{
  SimWorld sim(roomWithPillar(), quiet());
  EXPECT_TRUE(sim.poseIsFree({ 6.6, 5.0, 0.0 }));    // the nose 0.123 m short of the rim
  EXPECT_FALSE(sim.poseIsFree({ 6.75, 5.0, 0.0 }));  // the nose 0.027 m into it
  EXPECT_FALSE(sim.poseIsFree({ 7.0, 5.0, 1.0 }));   // the centre on the pillar's axis
  // The footprint's front-left corner (0.077, 0.155 ahead and left) diagonally off the pillar: 0.15 m
  // out in x and y it is 0.212 m from the axis, clear of the 0.2 m rim (a bounding-square test would
  // not say so); 0.14 m out, 0.198 m from it, it is inside.
  EXPECT_TRUE(sim.poseIsFree({ 7.0 - 0.15 - 0.077, 5.0 - 0.15 - 0.155, 0.0 }));
  EXPECT_FALSE(sim.poseIsFree({ 7.0 - 0.14 - 0.077, 5.0 - 0.14 - 0.155, 0.0 }));
  EXPECT_EQ(sim.poseProblem({ 6.75, 5.0, 0.0 }),
            "the robot's footprint at (6.75, 5, 0) (x from -0.205 to 0.077 m, y within +-0.155 m of the pose) overlaps "
            "wall 'pillar'");
  World w = roomWithPillar();
  w.starts.push_back({ "nose_in_pillar", { 6.75, 5.0, 0.0 } });
  EXPECT_EQ(constructionError(w),
            "world 'room': starts[3].pose: the robot's footprint at (6.75, 5, 0) (x from -0.205 to 0.077 m, y within "
            "+-0.155 m of the pose) overlaps wall 'pillar'");
  // Placed there anyway by a reset, it is in contact at once and collides on the first substep.
  sim.reset({ 6.75, 5.0, 0.0 });
  EXPECT_TRUE(sim.inContact());
  sim.takeCollisions();
  sim.step(kPeriod);
  const std::vector<CollisionEvent> events = sim.takeCollisions();
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].wall, "pillar");
}

TEST(SimWorld, RejectsACircleThatIsNotPlaceable)
{
  World w = roomWithPillar();
  w.circles[0].radius = 0.0;
  EXPECT_EQ(constructionError(w), "world 'room': circles[0].radius: must be > 0 and finite, got 0");
  w.circles[0].radius = std::nan("");
  EXPECT_EQ(constructionError(w), "world 'room': circles[0].radius: must be > 0 and finite, got nan");
  w = roomWithPillar();
  w.circles[0].center.x = 999.9;
  EXPECT_EQ(constructionError(w),
            "world 'room': circles[0]: centre (999.9, 5) and radius 0.2 reach outside the world's coordinate range "
            "+-1000 m");
  EXPECT_EQ(constructionError(roomWithPillar()), "");
}

TEST(SimWorld, SameInputsGiveBitIdenticalRuns)
{
  const auto run = [](std::vector<float>& scans, std::vector<double>& poses) {
    SimConfig c;
    c.lds.seed = 5;
    c.odom_noise_linear = 0.02;
    World w = room();
    w.starts = { { "s", { 8.0, 2.0, 0.3 } } };
    SimWorld sim(w, c);
    std::vector<float> r;
    for (int i = 0; i < 300; ++i)
    {
      sim.setCommand(0.26, std::sin(0.05 * i) * 1.5, sim.time());
      sim.step(kPeriod);
      sim.scan(r);
      scans.insert(scans.end(), r.begin(), r.end());
      poses.insert(poses.end(), { sim.pose().x, sim.pose().y, sim.pose().yaw, sim.odomPose().x });
      if (!sim.takeCollisions().empty())
        sim.reset(sim.randomStart().pose);
    }
  };
  std::vector<float> s1, s2;
  std::vector<double> p1, p2;
  run(s1, p1);
  run(s2, p2);
  ASSERT_EQ(s1.size(), s2.size());
  ASSERT_EQ(p1.size(), p2.size());
  EXPECT_EQ(std::memcmp(s1.data(), s2.data(), s1.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(p1.data(), p2.data(), p1.size() * sizeof(double)), 0);
}

// --- sim-to-real: latency, acceleration limits (dropouts: test_lds_model) ---

constexpr double kSubstep = 0.01;  // the default max_substep

TEST(SimWorld, LatencyDelaysTheResponseByItsSubsteps)
{
  SimConfig c = quiet();
  c.latency = 0.05;
  SimWorld sim(room(), c);
  sim.setCommand(0.2, 0.0, sim.time());
  EXPECT_DOUBLE_EQ(sim.command().linear, 0.0);  // in flight
  for (int k = 0; k < 5; ++k)
  {
    sim.step(kSubstep);
    EXPECT_EQ(sim.velocity().linear, 0.0) << "substep " << k;
  }
  EXPECT_EQ(sim.pose().x, 5.0);
  sim.step(kSubstep);
  EXPECT_NEAR(sim.velocity().linear, 0.2, kExact);
  EXPECT_DOUBLE_EQ(sim.command().linear, 0.2);
  EXPECT_NEAR(sim.pose().x, 5.0 + 0.2 * kSubstep, kExact);
}

TEST(SimWorld, LatencyOfOnePeriodActsInTheNextPeriodInLockstep)
{
  SimConfig c = quiet();
  c.latency = kPeriod;
  SimWorld sim(room(), c);
  sim.setCommand(0.2, 0.0, sim.time());
  sim.step(kPeriod);
  EXPECT_EQ(sim.pose().x, 5.0);
  // The second command is in flight for this whole period: the first one drives it.
  sim.setCommand(0.1, 0.0, sim.time());
  sim.step(kPeriod);
  EXPECT_NEAR(sim.pose().x, 5.0 + 0.2 * kPeriod, kExact);
  sim.setCommand(0.0, 0.0, sim.time());
  sim.step(kPeriod);
  EXPECT_NEAR(sim.pose().x, 5.0 + 0.3 * kPeriod, kExact);
}

TEST(SimWorld, ACommandDueInsideASubstepActsFromItsDueTime)
{
  SimConfig c = quiet();
  c.latency = 0.035;
  SimWorld sim(room(), c);
  sim.setCommand(0.2, 0.0, sim.time());
  sim.step(kPeriod);
  EXPECT_NEAR(sim.pose().x, 5.0 + 0.2 * (kPeriod - 0.035), kExact);
  EXPECT_EQ(sim.timeNs(), 100000000);
}

TEST(SimWorld, TheCommandTimeoutCountsFromTheCommandsArrival)
{
  SimConfig c = quiet();
  c.latency = 0.3;
  c.cmd_timeout = 0.5;
  SimWorld sim(room(), c);
  sim.setCommand(0.2, 0.0, 0.0);
  sim.step(2.0);
  // Arrives at 0.3 s, drives until the timeout 0.5 s later (and the substep that crosses it).
  EXPECT_NEAR(sim.pose().x, 5.0 + 0.2 * 0.51, kExact);
}

TEST(SimWorld, AResetDropsTheCommandsInFlight)
{
  SimConfig c = quiet();
  c.latency = kPeriod;
  SimWorld sim(room(), c);
  sim.setCommand(0.2, 0.0, sim.time());
  sim.reset(room().starts.front().pose);
  sim.step(0.5);
  EXPECT_EQ(sim.pose().x, 5.0);
}

TEST(SimWorld, AccelerationNeverExceedsTheLimit)
{
  SimConfig c = quiet();
  c.accel_limits = true;
  SimWorld sim(room(), c);
  const double max_dv = c.robot.max_linear_accel * kSubstep;
  const double max_dw = c.robot.max_angular_accel * kSubstep;
  Velocity2D before = sim.velocity();
  double largest_dv = 0.0;
  double largest_dw = 0.0;
  // Straight ahead at full speed, then stop; then hard left on the spot, then hard right: every
  // change ramps. (Driving and turning at once would turn the body within each substep, and
  // velocity() projects the speed on the heading at its end.) A command every period, as a
  // controller sends them (cmd_timeout).
  const auto command = [](int k) {
    if (k < 100)
      return Velocity2D{ 0.26, 0.0 };
    if (k < 200)
      return Velocity2D{ 0.0, 0.0 };
    if (k < 300)
      return Velocity2D{ 0.0, 1.82 };
    return Velocity2D{ 0.0, -1.82 };
  };
  for (int k = 0; k < 450; ++k)
  {
    if (k % 10 == 0)
      sim.setCommand(command(k).linear, command(k).angular, sim.time());
    sim.step(kSubstep);
    const Velocity2D now = sim.velocity();
    largest_dv = std::max(largest_dv, std::abs(now.linear - before.linear));
    largest_dw = std::max(largest_dw, std::abs(now.angular - before.angular));
    if (k == 9)
    {
      // 0.26 m/s at 2.5 m/s^2 takes 0.104 s: after 0.1 s it is 0.25 m/s.
      EXPECT_NEAR(now.linear, 10 * max_dv, kExact);
    }
    else if (k == 99)
    {
      EXPECT_NEAR(now.linear, 0.26, kExact);
    }
    else if (k == 199)
    {
      EXPECT_NEAR(now.linear, 0.0, kExact);
    }
    else if (k == 209)
    {
      EXPECT_NEAR(now.angular, 10 * max_dw, kExact);
    }
    else if (k == 299)
    {
      EXPECT_NEAR(now.angular, 1.82, kExact);  // 0.57 s at 3.2 rad/s^2
    }
    before = now;
  }
  // 3.64 rad/s from hard left to hard right take 1.14 s.
  EXPECT_NEAR(before.angular, -1.82, kExact);
  EXPECT_LE(largest_dv, max_dv + kExact);
  EXPECT_LE(largest_dw, max_dw + kExact);
  // The ramp is the limit itself, not slower.
  EXPECT_NEAR(largest_dv, max_dv, kExact);
  EXPECT_NEAR(largest_dw, max_dw, kExact);
}

TEST(SimWorld, AContactStopsTheWheelsAndTheyRampAgainFromRest)
{
  World w = room();
  w.starts = { { "near_east", { 9.0, 5.0, 0.0 } } };
  SimConfig c = quiet();
  c.accel_limits = true;
  SimWorld sim(w, c);
  bool hit = false;
  for (int i = 0; i < 60 && !hit; ++i)
  {
    sim.setCommand(0.26, 0.0, sim.time());
    sim.step(kPeriod);
    hit = !sim.takeCollisions().empty();
  }
  ASSERT_TRUE(hit);
  const double x = sim.pose().x;
  sim.setCommand(-0.26, 0.0, sim.time());
  sim.step(kPeriod);
  // From rest: -a dt, -2 a dt, ... -10 a dt over ten substeps (wheels still at full speed ahead
  // would keep it at the wall). ODE's push out of the wall adds under a millimetre.
  const double back = c.robot.max_linear_accel * kSubstep * kSubstep * 55.0;
  EXPECT_NEAR(sim.pose().x, x - back, kContactTravel);
}

TEST(SimWorld, BackToTheDefaultConditionsIsTheIdealRobotBitForBit)
{
  // Episode 1 under latency and acceleration limits, then the defaults again: episode 2 is the
  // one a simulator that never had them drives.
  const auto run = [](bool realism, std::vector<float>& scans, std::vector<double>& poses) {
    SimConfig c;
    c.lds.seed = 5;
    SimWorld sim(room(), c);
    const SimConditions ideal = sim.conditions();
    if (realism)
      sim.setConditions({ ideal.max_substep, 0.1, true, 0.0 });
    std::vector<float> r;
    for (int episode = 0; episode < 2; ++episode)
    {
      if (episode == 1)
        sim.setConditions(ideal);
      sim.reset(room().starts[1].pose);
      for (int i = 0; i < 100; ++i)
      {
        sim.setCommand(0.26, std::sin(0.05 * i) * 1.5, sim.time());
        sim.step(kPeriod);
        sim.scan(r);
        if (episode == 1)
        {
          scans.insert(scans.end(), r.begin(), r.end());
          poses.insert(poses.end(), { sim.pose().x, sim.pose().y, sim.pose().yaw });
        }
      }
    }
  };
  std::vector<float> s1, s2;
  std::vector<double> p1, p2;
  run(false, s1, p1);
  run(true, s2, p2);
  ASSERT_EQ(s1.size(), s2.size());
  ASSERT_EQ(p1.size(), p2.size());
  EXPECT_EQ(std::memcmp(s1.data(), s2.data(), s1.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(p1.data(), p2.data(), p1.size() * sizeof(double)), 0);
}

TEST(SimWorld, RejectsBadConditions)
{
  SimConfig c = quiet();
  c.latency = -0.1;
  EXPECT_THROW(SimWorld(room(), c), std::invalid_argument);
  c.latency = 2.0;
  EXPECT_THROW(SimWorld(room(), c), std::invalid_argument);
  c = quiet();
  c.lds.dropout = 1.5;
  EXPECT_THROW(SimWorld(room(), c), std::invalid_argument);
  SimWorld sim(room(), quiet());
  EXPECT_THROW(sim.setConditions({ 0.0, 0.0, false, 0.0 }), std::invalid_argument);
  EXPECT_THROW(sim.setConditions({ 0.01, 5.0, false, 0.0 }), std::invalid_argument);
  EXPECT_THROW(sim.setConditions({ 0.01, 0.0, false, -0.1 }), std::invalid_argument);
  EXPECT_EQ(sim.conditions().latency, 0.0);  // unchanged
}

}  // namespace
}  // namespace wallfollow_rl
