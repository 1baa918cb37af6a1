// Cost of one 360-beam LDS-01 scan in a world (default worlds/paper.yaml), with the grid index and
// without it, and of one full simulator step (command, 0.1 s of ODE physics in substeps, contact
// check, scan), with a plain timing loop, in the thread's CPU time. Usage: bench_scan [world.yaml] [iterations]
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "wallfollow_rl/ray_caster.hpp"
#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/world.hpp"

namespace
{
// The thread's CPU time, not the wall clock: on a machine shared with other work the figures then
// count this benchmark's own cycles (cache contention still shows).
struct Clock
{
  using time_point = double;  // s
  static time_point now()
  {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};

double microsSince(Clock::time_point start, int iterations)
{
  return (Clock::now() - start) * 1e6 / iterations;
}

// Poses spread over the free space of the world: its starts, shifted and turned a little per call.
std::vector<wallfollow_rl::Pose2D> posesOf(const wallfollow_rl::World& w, int n)
{
  std::vector<wallfollow_rl::Pose2D> out;
  for (int i = 0; i < n; ++i)
  {
    const auto& s = w.starts[static_cast<std::size_t>(i) % w.starts.size()].pose;
    const double k = 0.01 * (i / static_cast<int>(w.starts.size()) % 10);
    out.push_back({ s.x + k * std::cos(s.yaw), s.y + k * std::sin(s.yaw), s.yaw + 3.0 * k });
  }
  return out;
}

// The world plus 32 small pillars in a grid, for the 40-box comparison figure.
wallfollow_rl::World withPillars(wallfollow_rl::World w)
{
  for (int i = 0; i < 8; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      wallfollow_rl::Wall p;
      p.name = "pillar_" + std::to_string(i) + "_" + std::to_string(j);
      p.center = { 0.5 + static_cast<double>(i), 0.75 + 1.5 * static_cast<double>(j) };
      p.size = { 0.1, 0.1 };
      p.yaw = 0.1 * i;
      w.walls.push_back(p);
    }
  }
  return w;
}

// The grid-indexed cast, or (exhaustive) every edge and circle of the world.
double castMicros(const wallfollow_rl::World& world, const std::vector<wallfollow_rl::Pose2D>& poses, int iterations,
                  bool exhaustive = false)
{
  const wallfollow_rl::RayCaster caster(world, wallfollow_rl::BeamLayout{});
  std::vector<double> ranges;
  volatile double sink = 0.0;
  const auto t0 = Clock::now();
  for (int i = 0; i < iterations; ++i)
  {
    const wallfollow_rl::Pose2D& pose = poses[static_cast<std::size_t>(i) % poses.size()];
    if (exhaustive)
      caster.castExhaustive(pose, 7.0, ranges);
    else
      caster.cast(pose, 7.0, ranges);
    sink = sink + ranges[90];
  }
  return microsSince(t0, iterations);
}

// The benchmark proper; throws on a bad world.
int run(const std::string& path, int iterations)
{
  const wallfollow_rl::World world = wallfollow_rl::loadWorld(path);
  const std::vector<wallfollow_rl::Pose2D> poses = posesOf(world, 64);
  volatile double sink = 0.0;

  // What a caster costs to set up (the grids; once per world loaded) and its first cast from each
  // pose, which builds the visible set of the pose's cell (once per cell).
  std::vector<double> ranges;
  auto t_build = Clock::now();
  const wallfollow_rl::RayCaster fresh(world, wallfollow_rl::BeamLayout{});
  const double construct_ms = (Clock::now() - t_build) * 1e3;
  t_build = Clock::now();
  for (const wallfollow_rl::Pose2D& pose : poses)
  {
    fresh.cast(pose, 7.0, ranges);
    sink = sink + ranges[90];
  }
  const double first_us = microsSince(t_build, static_cast<int>(poses.size()));

  const double cast_us = castMicros(world, poses, iterations);
  const double exhaustive_us = castMicros(world, poses, iterations, true);
  const wallfollow_rl::World cluttered = withPillars(world);
  const double clutter_us = castMicros(cluttered, poses, iterations);

  wallfollow_rl::SimConfig config;
  wallfollow_rl::SimWorld sim(world, config);
  std::vector<float> readings;
  auto t0 = Clock::now();
  for (int i = 0; i < iterations; ++i)
  {
    sim.reset(poses[static_cast<std::size_t>(i) % poses.size()]);
    sim.scan(readings);
    sink = sink + readings[90];
  }
  const double scan_us = microsSince(t0, iterations);

  // Full steps along a wiggly path; a collision resets to the next start, as a trainer would.
  sim.reset(world.starts.front().pose);
  int collisions = 0;
  t0 = Clock::now();
  for (int i = 0; i < iterations; ++i)
  {
    sim.setCommand(0.2, 0.8 * std::sin(0.1 * i), sim.time());
    sim.step(0.1);
    sim.scan(readings);
    sink = sink + readings[0];
    if (!sim.takeCollisions().empty())
    {
      ++collisions;
      sim.reset(world.starts[static_cast<std::size_t>(collisions) % world.starts.size()].pose);
    }
  }
  const double step_us = microsSince(t0, iterations);

  std::printf("world %s: %zu walls (%zu edges), %zu circles, %d iterations\n", path.c_str(), world.walls.size(),
              4 * world.walls.size(), world.circles.size(), iterations);
  std::printf("ray cast, 360 beams (exact distances): %8.2f us\n", cast_us);
  std::printf("ray cast, 360 beams, every edge and circle (no grid): %8.2f us\n", exhaustive_us);
  std::printf("ray caster set-up: %8.2f ms; first cast from each of the %zu poses (building cell lists): %8.2f us\n",
              construct_ms, poses.size(), first_us);
  std::printf("ray cast, 360 beams, same world + 32 pillars (%zu boxes): %8.2f us\n", cluttered.walls.size(),
              clutter_us);
  std::printf("LDS-01 scan, 360 beams (reset + cast + noise): %8.2f us\n", scan_us);
  std::printf("full step (0.1 s, %d ODE substeps, contacts, scan): %8.2f us  (%d collisions)\n",
              static_cast<int>(std::ceil(0.1 / config.max_substep - 1e-9)), step_us, collisions);
  return sink == 12345.678 ? 1 : 0;
}
}  // namespace

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string(WORLDS_DIR) + "/paper.yaml";
  char* end = nullptr;
  const long iterations = argc > 2 ? std::strtol(argv[2], &end, 10) : 20000;
  if (argc > 3 || (argc > 2 && (*end != '\0' || iterations < 1 || iterations > 100000000)))
  {
    std::fprintf(stderr, "usage: bench_scan [world.yaml] [iterations (1..100000000, default 20000)]\n");
    return 2;
  }
  try
  {
    return run(path, static_cast<int>(iterations));
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "bench_scan: %s\n", e.what());
    return 1;
  }
}
