// Internal to world_generator.cpp: the room-frame pieces of a generated layout (see there).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "wallfollow_rl/pose2d.hpp"

namespace wallfollow_rl
{
namespace layout
{
enum class Kind
{
  stub,
  thick_wall,
  block,
  corridor,
  notch
};

struct Rect
{
  double x0, y0, x1, y1;
};

struct Side
{
  const char* name;
  const char* end_corner;
  Vec2 origin;
  Vec2 u;
  Vec2 v;
  double length;
};

// In the local frame of its side: u in [u0, u1], v in [0, depth]. Corner features end at the
// side's end (u1 = length) and stand on the next side too, over [0, depth] of it.
struct Feature
{
  Kind kind = Kind::stub;
  int side = 0;
  double u0 = 0.0, u1 = 0.0, depth = 0.0;
  double width = 0.0;      // corridor: free width; depth = width + thickness
  double thickness = 0.0;  // stub, thick wall, corridor wall
  Rect rect{};             // room frame, for the gap checks
  std::string name;
};

// A straight stretch of wall the follower drives along, wall on its right (room frame).
struct Run
{
  std::string name;
  Vec2 p;
  Vec2 dir;
  double length;
};

struct Checkpoint
{
  std::string name;
  Rect box;
};

inline bool isCorner(Kind k)
{
  return k == Kind::corridor || k == Kind::notch;
}
inline double round2(double x)
{
  return std::round(x * 100.0) / 100.0;
}
inline Vec2 add(const Vec2& a, const Vec2& b, double k)
{
  return { a.x + k * b.x, a.y + k * b.y };
}
inline Vec2 left(const Vec2& d)
{
  return { -d.y, d.x };
}

inline Vec2 at(const Side& s, double u, double v)
{
  return add(add(s.origin, s.u, u), s.v, v);
}

inline Rect rectOf(const Side& s, double u0, double u1, double v0, double v1)
{
  const Vec2 a = at(s, u0, v0);
  const Vec2 b = at(s, u1, v1);
  return { std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y) };
}

inline double distance(const Rect& a, const Rect& b)
{
  const double dx = std::max({ 0.0, a.x0 - b.x1, b.x0 - a.x1 });
  const double dy = std::max({ 0.0, a.y0 - b.y1, b.y0 - a.y1 });
  return std::hypot(dx, dy);
}

inline std::string fmt(double x)
{
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", x);
  return b;
}

}  // namespace layout
}  // namespace wallfollow_rl
