#include "wallfollow_rl/sim_world.hpp"

#include <ode/ode.h>

#include "wallfollow_rl/uniform_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
constexpr int kMaxContactsPerPair = 4;
constexpr double kWallHeight = 0.5;   // m: taller than the robot, so every overlap in plan is a contact
constexpr double kContactErp = 0.2;   // share of a penetration ODE removes per substep
constexpr double kContactCell = 1.0;  // m: cells of the contact candidates' grid (the robot spans ~0.4 m)

// ODE once per process, and its data once per thread that builds a simulator (the checkpoint
// selection drives its starts on several threads, each start in a SimWorld of its own; ODE asks
// every thread that calls it to allocate its data first).
void initOdeOnce()
{
  static std::once_flag flag;
  std::call_once(flag, [] { dInitODE2(0); });
  thread_local const bool allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  if (!allocated)
    throw std::runtime_error("ODE could not allocate its data for this thread");
}

double clampAbs(double v, double limit)
{
  return std::max(-limit, std::min(limit, v));
}

// Moves `from` towards `to` by at most `max_change`.
double approach(double from, double to, double max_change)
{
  return from + clampAbs(to - from, max_change);
}

void checkRealism(double latency, double dropout, const RobotConfig& robot)
{
  if (!(robot.max_linear_accel > 0.0) || !(robot.max_angular_accel > 0.0))
  {
    throw std::invalid_argument("RobotConfig: max_linear_accel and max_angular_accel must be > 0");
  }
  if (!(latency >= 0.0 && latency <= kMaxLatency))
  {
    std::ostringstream why;
    why << "SimConfig: latency must be in [0, " << kMaxLatency << "] s";
    throw std::invalid_argument(why.str());
  }
  if (!(dropout >= 0.0 && dropout <= 1.0))
  {
    throw std::invalid_argument("SimConfig: lds.dropout must be a share in [0, 1]");
  }
}

std::string showPose(const Pose2D& p)
{
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ", " << p.yaw << ")";
  return out.str();
}

// "" when `p` can be handed to ODE as a robot pose.
std::string rangeProblem(const Pose2D& p)
{
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw))
  {
    return "pose " + showPose(p) + " is not finite";
  }
  if (std::abs(p.x) > kMaxWorldCoordinate || std::abs(p.y) > kMaxWorldCoordinate)
  {
    std::ostringstream out;
    out << "pose " << showPose(p) << " is outside the world's coordinate range +-" << kMaxWorldCoordinate << " m";
    return out.str();
  }
  return "";
}

void setPlanarPose(dGeomID geom, const Pose2D& p, double z)
{
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 0, 1, p.yaw);
  dGeomSetPosition(geom, p.x, p.y, z);
  dGeomSetRotation(geom, r);
}
}  // namespace

struct SimWorld::Ode
{
  struct Hit
  {
    int wall;
    dContactGeom geom;
  };

  dWorldID world = nullptr;
  // The world's own (self-threaded: in the calling thread) stepping implementation. Without one,
  // every world steps through ODE's one default implementation, which two threads stepping their
  // worlds at once corrupt (an ODE internal error, then abort).
  dThreadingImplementationID threading = nullptr;
  // The static geoms, walls then circles (index = nameOf's), outside any ODE space: a space's
  // collide2 tests every geom it holds, so the candidates near the robot come from `grid` instead.
  std::vector<dGeomID> geoms;
  std::vector<std::array<dReal, 6>> aabbs;
  UniformGrid grid;
  std::vector<int> candidates;
  std::vector<std::uint32_t> marks;
  std::uint32_t mark = 0;
  dJointGroupID contact_group = nullptr;
  dBodyID body = nullptr;
  dGeomID robot = nullptr;
  dGeomID probe = nullptr;  // a copy of the robot box without a body, for poseIsFree()
  double z = 0.0;           // height of the body origin
  std::vector<Hit> hits;

  void addStatic(dGeomID g)
  {
    dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::intptr_t>(geoms.size())));
    geoms.push_back(g);
    std::array<dReal, 6> box;
    dGeomGetAABB(g, box.data());
    aabbs.push_back(box);
  }

  void buildGrid()
  {
    if (geoms.empty())
      return;
    Box2D all{ aabbs[0][0], aabbs[0][2], aabbs[0][1], aabbs[0][3] };
    for (const auto& b : aabbs)
    {
      all = { std::min(all.x_lo, b[0]), std::min(all.y_lo, b[2]), std::max(all.x_hi, b[1]), std::max(all.y_hi, b[3]) };
    }
    grid = UniformGrid(all, kContactCell);
    for (std::size_t i = 0; i < aabbs.size(); ++i)
    {
      grid.add({ aabbs[i][0], aabbs[i][2], aabbs[i][1], aabbs[i][3] }, static_cast<std::uint32_t>(i));
    }
    grid.finish();
    marks.assign(geoms.size(), 0);
  }

  // What dSpaceCollide2(geom, space) did with every static geom in one dSimpleSpace, on the
  // candidates only: the same order (a simple space visits its geoms newest first, i.e. by falling
  // index), the same AABB test, dCollide(geom, static), so the contacts are the same, bit for bit.
  void collide(dGeomID geom)
  {
    hits.clear();
    if (geoms.empty())
      return;
    dReal box[6];
    dGeomGetAABB(geom, box);
    candidates.clear();
    if (++mark == 0)
    {
      std::fill(marks.begin(), marks.end(), 0);
      mark = 1;
    }
    const long i0 = std::max(grid.column(box[0]), 0L);
    const long i1 = std::min(grid.column(box[1]), grid.nx() - 1);
    const long j0 = std::max(grid.row(box[2]), 0L);
    const long j1 = std::min(grid.row(box[3]), grid.ny() - 1);
    for (long j = j0; j <= j1; ++j)
    {
      for (long i = i0; i <= i1; ++i)
      {
        for (const std::uint32_t* it = grid.begin(i, j); it != grid.end(i, j); ++it)
        {
          if (marks[*it] != mark)
          {
            marks[*it] = mark;
            candidates.push_back(static_cast<int>(*it));
          }
        }
      }
    }
    std::sort(candidates.begin(), candidates.end(), std::greater<int>());
    for (const int k : candidates)
    {
      const std::array<dReal, 6>& b = aabbs[static_cast<std::size_t>(k)];
      if (b[0] > box[1] || b[1] < box[0] || b[2] > box[3] || b[3] < box[2] || b[4] > box[5] || b[5] < box[4])
        continue;
      dContactGeom contacts[kMaxContactsPerPair];
      const int n =
          dCollide(geom, geoms[static_cast<std::size_t>(k)], kMaxContactsPerPair, contacts, sizeof(dContactGeom));
      for (int c = 0; c < n; ++c)
      {
        hits.push_back({ k, contacts[c] });
      }
    }
  }

  ~Ode()
  {
    if (probe)
      dGeomDestroy(probe);
    if (robot)
      dGeomDestroy(robot);
    for (const dGeomID g : geoms)
      dGeomDestroy(g);
    if (contact_group)
      dJointGroupDestroy(contact_group);
    if (world)
      dWorldDestroy(world);
    if (threading)
      dThreadingFreeImplementation(threading);
  }
};

SimWorld::SimWorld(const World& world, SimConfig config)
  : world_(world),
    config_(config),
    caster_(world, config.beams),
    lds_(config.lds),
    rng_(config.seed),
    ode_(std::make_unique<Ode>())
{
  const RobotConfig& r = config_.robot;
  if (!(config_.max_substep > 0.0) || !(r.mass > 0.0) || !(r.max_linear >= 0.0) || !(r.max_angular >= 0.0) ||
      !(r.footprint_x_max > r.footprint_x_min) || !(r.footprint_half_width > 0.0) || !(r.height > 0.0))
  {
    throw std::invalid_argument("SimConfig: substep, mass, footprint and height must be > 0, limits >= 0");
  }
  checkRealism(config_.latency, config_.lds.dropout, config_.robot);
  // The loader checks files; worlds built in code get the same geometry checks here.
  for (std::size_t i = 0; i < world_.walls.size(); ++i)
  {
    for (const Vec2& c : world_.walls[i].corners())
    {
      if (!(std::abs(c.x) <= kMaxWorldCoordinate && std::abs(c.y) <= kMaxWorldCoordinate))
      {
        std::ostringstream out;
        out << label() << ": walls[" << i << "]: reaches (" << c.x << ", " << c.y
            << "), outside the world's coordinate range +-" << kMaxWorldCoordinate << " m";
        throw WorldError(out.str());
      }
    }
  }
  for (std::size_t i = 0; i < world_.circles.size(); ++i)
  {
    const Circle& c = world_.circles[i];
    std::ostringstream out;
    out << label() << ": circles[" << i << "]";
    if (!(c.radius > 0.0) || !std::isfinite(c.radius))
    {
      out << ".radius: must be > 0 and finite, got " << c.radius;
      throw WorldError(out.str());
    }
    if (!(std::abs(c.center.x) + c.radius <= kMaxWorldCoordinate &&
          std::abs(c.center.y) + c.radius <= kMaxWorldCoordinate))
    {
      out << ": centre (" << c.center.x << ", " << c.center.y << ") and radius " << c.radius
          << " reach outside the world's coordinate range +-" << kMaxWorldCoordinate << " m";
      throw WorldError(out.str());
    }
  }
  if (world_.starts.empty())
  {
    throw WorldError(label() + ": starts: must be a non-empty list");
  }
  initOdeOnce();
  Ode& o = *ode_;
  o.world = dWorldCreate();
  o.threading = dThreadingAllocateSelfThreadedImplementation();
  if (!o.threading)
    throw std::runtime_error("ODE could not allocate a stepping implementation");
  dWorldSetStepThreadingImplementation(o.world, dThreadingImplementationGetFunctions(o.threading), o.threading);
  dWorldSetGravity(o.world, 0, 0, 0);
  dWorldSetERP(o.world, kContactErp);
  dWorldSetAutoDisableFlag(o.world, 0);
  o.contact_group = dJointGroupCreate(0);
  for (const Wall& w : world_.walls)
  {
    const dGeomID g = dCreateBox(nullptr, w.size.x, w.size.y, kWallHeight);
    setPlanarPose(g, { w.center.x, w.center.y, w.yaw }, 0.5 * kWallHeight);
    o.addStatic(g);
  }
  // Circles after the walls, numbered on from them (nameOf); a cylinder's axis is its own z.
  for (const Circle& c : world_.circles)
  {
    const dGeomID g = dCreateCylinder(nullptr, c.radius, kWallHeight);
    setPlanarPose(g, { c.center.x, c.center.y, 0.0 }, 0.5 * kWallHeight);
    o.addStatic(g);
  }
  o.buildGrid();
  const double length = r.footprint_x_max - r.footprint_x_min;
  const double width = 2.0 * r.footprint_half_width;
  const double centre_x = 0.5 * (r.footprint_x_max + r.footprint_x_min);
  o.z = 0.5 * r.height;
  o.body = dBodyCreate(o.world);
  dMass mass;
  dMassSetBoxTotal(&mass, r.mass, length, width, r.height);
  dBodySetMass(o.body, &mass);
  // Exact rotation for the commanded angular velocity (the default first-order update drifts).
  dBodySetFiniteRotationMode(o.body, 1);
  o.robot = dCreateBox(nullptr, length, width, r.height);
  dGeomSetBody(o.robot, o.body);
  dGeomSetOffsetPosition(o.robot, centre_x, 0, 0);
  o.probe = dCreateBox(nullptr, length, width, r.height);
  for (std::size_t i = 0; i < world_.starts.size(); ++i)
  {
    const std::string problem = poseProblem(world_.starts[i].pose);
    if (!problem.empty())
    {
      throw WorldError(label() + ": starts[" + std::to_string(i) + "].pose: " + problem);
    }
  }
  reset(world_.starts.front().pose);
}

SimWorld::~SimWorld() = default;

const std::string& SimWorld::nameOf(int index) const
{
  const auto i = static_cast<std::size_t>(index);
  return i < world_.walls.size() ? world_.walls[i].name : world_.circles[i - world_.walls.size()].name;
}

std::string SimWorld::label() const
{
  return world_.source.empty() ? "world '" + world_.name + "'" : world_.source;
}

void SimWorld::reset(const Pose2D& pose)
{
  const std::string problem = rangeProblem(pose);
  if (!problem.empty())
  {
    throw std::invalid_argument("SimWorld::reset: " + problem);
  }
  Ode& o = *ode_;
  dMatrix3 rot;
  dRFromAxisAndAngle(rot, 0, 0, 1, pose.yaw);
  dBodySetPosition(o.body, pose.x, pose.y, o.z);
  dBodySetRotation(o.body, rot);
  dBodySetLinearVel(o.body, 0, 0, 0);
  dBodySetAngularVel(o.body, 0, 0, 0);
  command_ = {};
  command_active_ = false;
  in_flight_.clear();
  wheels_ = {};
  odom_pose_ = {};
  odom_velocity_ = {};
  touching_.clear();
  collisions_.clear();
  begun_inside_.clear();
  detectContacts(time_ns_);
  // Held back: callers drop what a reset found before their first step, and the contact would
  // then never be new again, however far the robot drove inside the wall.
  begun_inside_.swap(collisions_);
}

const Start& SimWorld::randomStart()
{
  const auto n = static_cast<std::uint64_t>(world_.starts.size());
  return world_.starts[static_cast<std::size_t>(rng_.bits() % n)];
}

bool SimWorld::setCommand(double linear, double angular, double stamp)
{
  if (!std::isfinite(linear) || !std::isfinite(angular) || !std::isfinite(stamp))
  {
    return false;
  }
  const Velocity2D command{ clampAbs(linear, config_.robot.max_linear), clampAbs(angular, config_.robot.max_angular) };
  if (config_.latency > 0.0)
  {
    const PendingCommand pending{ static_cast<std::int64_t>(std::llround((stamp + config_.latency) * 1e9)), command };
    const auto later = std::upper_bound(in_flight_.begin(), in_flight_.end(), pending.due_ns,
                                        [](std::int64_t due, const PendingCommand& p) { return due < p.due_ns; });
    in_flight_.insert(later, pending);
    return true;
  }
  command_ = command;
  command_active_ = true;
  command_stamp_ = stamp;
  return true;
}

void SimWorld::applyDueCommands()
{
  while (!in_flight_.empty() && in_flight_.front().due_ns <= time_ns_)
  {
    command_ = in_flight_.front().command;
    command_active_ = true;
    command_stamp_ = static_cast<double>(in_flight_.front().due_ns) * 1e-9;
    in_flight_.pop_front();
  }
}

void SimWorld::setConditions(const SimConditions& conditions)
{
  if (!(conditions.max_substep > 0.0) || !std::isfinite(conditions.max_substep))
  {
    throw std::invalid_argument("SimConditions: max_substep must be > 0 s");
  }
  checkRealism(conditions.latency, conditions.dropout, config_.robot);
  config_.max_substep = conditions.max_substep;
  config_.latency = conditions.latency;
  config_.accel_limits = conditions.accel_limits;
  config_.lds.dropout = conditions.dropout;
  lds_.setDropout(conditions.dropout);
}

SimConditions SimWorld::conditions() const
{
  return { config_.max_substep, config_.latency, config_.accel_limits, config_.lds.dropout };
}

void SimWorld::step(double dt)
{
  if (!(dt > 0.0) || !std::isfinite(dt))
  {
    return;
  }
  const auto n = static_cast<std::int64_t>(std::max(1.0, std::ceil(dt / config_.max_substep - 1e-9)));
  const auto total_ns = static_cast<std::int64_t>(std::llround(dt * 1e9));
  const std::int64_t start_ns = time_ns_;
  for (std::int64_t k = 0; k < n; ++k)
  {
    const std::int64_t end_ns = start_ns + total_ns * (k + 1) / n;
    // A command in flight acts from its due time on: a substep it falls inside is split there.
    for (;;)
    {
      applyDueCommands();
      const bool split = !in_flight_.empty() && in_flight_.front().due_ns < end_ns;
      const std::int64_t until = split ? in_flight_.front().due_ns : end_ns;
      substep(static_cast<double>(until - time_ns_) * 1e-9, until);
      if (!split)
      {
        break;
      }
    }
  }
}

Velocity2D SimWorld::ramp(const Velocity2D& target, double dt) const
{
  if (!config_.accel_limits)
  {
    return target;
  }
  return { approach(wheels_.linear, target.linear, config_.robot.max_linear_accel * dt),
           approach(wheels_.angular, target.angular, config_.robot.max_angular_accel * dt) };
}

void SimWorld::advanceTime(double dt)
{
  if (dt > 0.0 && std::isfinite(dt))
  {
    time_ns_ += static_cast<std::int64_t>(std::llround(dt * 1e9));
  }
}

void SimWorld::substep(double dt, std::int64_t end_ns)
{
  Ode& o = *ode_;
  const bool timed_out = config_.cmd_timeout > 0.0 && time() - command_stamp_ > config_.cmd_timeout;
  const Velocity2D v = ramp(command_active_ && !timed_out ? command_ : Velocity2D{}, dt);
  wheels_ = v;
  const Pose2D before = pose();
  // The wheels set the body's velocity; ODE's contact joints then keep it out of the walls.
  dBodySetLinearVel(o.body, v.linear * std::cos(before.yaw), v.linear * std::sin(before.yaw), 0);
  dBodySetAngularVel(o.body, 0, 0, v.angular);
  for (const Ode::Hit& h : o.hits)
  {
    dContact c{};
    c.surface.mode = 0;
    c.surface.mu = 0.0;
    c.geom = h.geom;
    const dJointID j = dJointCreateContact(o.world, o.contact_group, &c);
    dJointAttach(j, o.body, nullptr);
  }
  // dWorldStep, not dWorldQuickStep: quickstep shuffles constraints with ODE's global random state.
  dWorldStep(o.world, dt);
  dJointGroupEmpty(o.contact_group);
  keepPlanar();
  time_ns_ = end_ns;
  integrateOdometry(before, pose(), dt);
  detectContacts(time_ns_);
}

void SimWorld::keepPlanar()
{
  Ode& o = *ode_;
  const dReal* p = dBodyGetPosition(o.body);
  const dReal* w = dBodyGetAngularVel(o.body);
  const dReal* v = dBodyGetLinearVel(o.body);
  const Pose2D now = pose();
  dMatrix3 rot;
  dRFromAxisAndAngle(rot, 0, 0, 1, now.yaw);
  dBodySetPosition(o.body, p[0], p[1], o.z);
  dBodySetRotation(o.body, rot);
  dBodySetAngularVel(o.body, 0, 0, w[2]);
  dBodySetLinearVel(o.body, v[0], v[1], 0);
}

void SimWorld::detectContacts(std::int64_t now_ns)
{
  Ode& o = *ode_;
  o.collide(o.robot);
  std::vector<int> touching;
  bool began = !begun_inside_.empty();
  for (CollisionEvent& e : begun_inside_)
  {
    e.time = static_cast<double>(now_ns) * 1e-9;
    e.time_ns = now_ns;
    e.pose = pose();
    collisions_.push_back(std::move(e));
  }
  begun_inside_.clear();
  for (const Ode::Hit& h : o.hits)
  {
    if (std::find(touching.begin(), touching.end(), h.wall) != touching.end())
    {
      continue;
    }
    touching.push_back(h.wall);
    if (std::find(touching_.begin(), touching_.end(), h.wall) == touching_.end())
    {
      began = true;
      collisions_.push_back(
          { static_cast<double>(now_ns) * 1e-9, now_ns, pose(), { h.geom.pos[0], h.geom.pos[1] }, nameOf(h.wall) });
    }
  }
  if (began)
  {
    // A new contact stops the robot; it moves again on the next command.
    command_active_ = false;
    command_ = {};
    wheels_ = {};
    dBodySetLinearVel(o.body, 0, 0, 0);
    dBodySetAngularVel(o.body, 0, 0, 0);
  }
  touching_ = std::move(touching);
}

void SimWorld::integrateOdometry(const Pose2D& before, const Pose2D& after, double dt)
{
  const double c = std::cos(before.yaw);
  const double s = std::sin(before.yaw);
  Pose2D delta{ c * (after.x - before.x) + s * (after.y - before.y),
                -s * (after.x - before.x) + c * (after.y - before.y), normalizeAngle(after.yaw - before.yaw) };
  if (config_.odom_noise_linear > 0.0)
  {
    const double k = 1.0 + config_.odom_noise_linear * rng_.normal();
    delta.x *= k;
    delta.y *= k;
  }
  if (config_.odom_noise_angular > 0.0)
  {
    delta.yaw *= 1.0 + config_.odom_noise_angular * rng_.normal();
  }
  odom_pose_ = compose(odom_pose_, delta);
  odom_velocity_ = { std::hypot(delta.x, delta.y) * (delta.x < 0.0 ? -1.0 : 1.0) / dt, delta.yaw / dt };
}

Pose2D SimWorld::pose() const
{
  const dReal* p = dBodyGetPosition(ode_->body);
  const dReal* r = dBodyGetRotation(ode_->body);
  return { p[0], p[1], std::atan2(r[4], r[0]) };
}

Velocity2D SimWorld::velocity() const
{
  const dReal* v = dBodyGetLinearVel(ode_->body);
  const dReal* w = dBodyGetAngularVel(ode_->body);
  const double yaw = pose().yaw;
  return { v[0] * std::cos(yaw) + v[1] * std::sin(yaw), w[2] };
}

Pose2D SimWorld::scanPose() const
{
  return compose(pose(), config_.robot.scan_mount);
}

void SimWorld::exactRanges(std::vector<double>& distances) const
{
  caster_.cast(scanPose(), config_.lds.range_max * 2.0, distances);
}

void SimWorld::scan(std::vector<float>& readings)
{
  exactRanges(distances_);
  lds_.measure(distances_, readings);
}

std::vector<CollisionEvent> SimWorld::takeCollisions()
{
  std::vector<CollisionEvent> out;
  out.swap(collisions_);
  return out;
}

std::string SimWorld::poseProblem(const Pose2D& pose) const
{
  const std::string problem = rangeProblem(pose);
  if (!problem.empty())
  {
    return problem;
  }
  const int wall = firstOverlap(pose);
  if (wall < 0)
  {
    return "";
  }
  const RobotConfig& r = config_.robot;
  std::ostringstream why;
  why << "the robot's footprint at " << showPose(pose) << " (x from " << r.footprint_x_min << " to "
      << r.footprint_x_max << " m, y within +-" << r.footprint_half_width << " m of the pose) overlaps wall '"
      << nameOf(wall) << "'";
  return why.str();
}

bool SimWorld::poseIsFree(const Pose2D& pose) const
{
  return firstOverlap(pose) < 0;
}

int SimWorld::firstOverlap(const Pose2D& pose) const
{
  Ode& o = *ode_;
  const RobotConfig& r = config_.robot;
  setPlanarPose(o.probe, compose(pose, { 0.5 * (r.footprint_x_max + r.footprint_x_min), 0.0, 0.0 }), o.z);
  const std::vector<Ode::Hit> saved = o.hits;
  o.collide(o.probe);
  const int wall = o.hits.empty() ? -1 : o.hits.front().wall;
  o.hits = saved;
  return wall;
}

}  // namespace wallfollow_rl
