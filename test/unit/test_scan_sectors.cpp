#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "wallfollow_rl/scan_sectors.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

ScanView viewOf(const std::vector<float>& r, double angle_min, double inc, double rmin = 0.12, double rmax = 3.5)
{
  ScanView v;
  v.angle_min = angle_min;
  v.angle_increment = inc;
  v.range_min = rmin;
  v.range_max = rmax;
  v.ranges = r.data();
  v.size = r.size();
  return v;
}

TEST(ScanSectors, PicksBeamsByAngle360)
{
  std::vector<float> r(360, 3.0F);
  ScanView v = viewOf(r, 0.0, 1.0 * kDeg);
  EXPECT_EQ(sectorBeams(v, { 245, 335 }).size(), 91U);  // 245..335 inclusive
  EXPECT_EQ(sectorBeams(v, { -30, 30 }).size(), 61U);   // 330..359 and 0..30
  EXPECT_EQ(sectorBeams(v, { -90, 0 }).size(), 91U);
  EXPECT_EQ(sectorBeams(v, { 45, 135 }).size(), 91U);
  r[300] = 0.4F;
  r[10] = 0.9F;
  EXPECT_FLOAT_EQ(sectorMin(v, { 245, 335 }), 0.4F);
  EXPECT_FLOAT_EQ(sectorMin(v, { -30, 30 }), 0.9F);
  EXPECT_FLOAT_EQ(sectorMin(v, { 45, 135 }), 3.0F);
}

// The kept beam lists against inSector beam by beam, for layouts whose beams sit on sector bounds
// and for ones that do not, both conversions to degrees, and a layout that changes between calls
// (the kept list of another layout must not be reused).
TEST(ScanSectors, KeptBeamListsAreWhatInSectorSaysForEveryLayout)
{
  struct Layout
  {
    std::size_t size;
    double angle_min;
    double inc;
  };
  const Layout layouts[] = { { 360, 0.0, 1.0 * kDeg },          { 720, 0.0, 0.5 * kDeg },
                             { 230, -M_PI, 2 * M_PI / 230.0 },  { 360, 0.3 * kDeg, 1.0 * kDeg },
                             { 360, 0.0, 1.0 * kDeg + 1e-12 }, { 100, -0.5, 0.01 } };
  const Sector sectors[] = { { 245, 335 }, { -30, 30 }, { -90, 0 }, { 45, 135 }, { 0, 360 }, { 300, 300 }, { 17.3, 18.1 } };
  for (int round = 0; round < 2; ++round)
  {
    for (const Layout& l : layouts)
    {
      std::vector<float> r(l.size, 1.0F);
      const ScanView v = viewOf(r, l.angle_min, l.inc);
      for (const Sector& sector : sectors)
      {
        for (const DegreesOf how : { DegreesOf::kScaled, DegreesOf::kDivided })
        {
          std::vector<std::uint32_t> expected;
          for (std::size_t i = 0; i < l.size; ++i)
          {
            const double a = l.angle_min + static_cast<double>(i) * l.inc;
            if (inSector(how == DegreesOf::kScaled ? a * (180.0 / M_PI) : a * 180.0 / M_PI, sector))
              expected.push_back(static_cast<std::uint32_t>(i));
          }
          EXPECT_EQ(sectorBeamIndices(v, sector, how), expected)
              << l.size << " beams from " << l.angle_min << ", sector " << sector.from_deg << ".." << sector.to_deg;
        }
      }
    }
  }
}

// sectorMin over the kept list against the minimum over every beam inSector accepts, on random
// ranges (NaN, inf, 0 and out-of-range readings among them).
TEST(ScanSectors, SectorMinEqualsTheFullSweepOnRandomScans)
{
  unsigned seed = 12345;
  const auto next = [&seed] {
    seed = seed * 1103515245U + 12345U;
    return static_cast<float>((seed >> 8) & 0xFFFF) / 65536.0F;
  };
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<float> r(360);
    for (float& x : r)
    {
      const float u = next();
      x = u < 0.05F ? std::numeric_limits<float>::quiet_NaN() : u < 0.1F ? INFINITY : u < 0.12F ? 0.0F : 4.0F * next();
    }
    const ScanView v = viewOf(r, trial % 2 == 0 ? 0.0 : -M_PI, 1.0 * kDeg);
    for (const Sector& sector : { Sector{ 245, 335 }, Sector{ -30, 30 }, Sector{ 290, 340 } })
    {
      double expected = v.range_max;
      for (std::size_t i = 0; i < r.size(); ++i)
      {
        const double a = v.angle_min + static_cast<double>(i) * v.angle_increment;
        if (isReturn(r[i], v.range_min, v.range_max) && r[i] < expected && inSector(a * (180.0 / M_PI), sector))
          expected = r[i];
      }
      EXPECT_EQ(sectorMin(v, sector), expected) << "trial " << trial;
    }
  }
}

TEST(ScanSectors, BeamOnBoundIsInsideAndNeighbourOutside)
{
  std::vector<float> r(360, 3.0F);
  ScanView v = viewOf(r, 0.0, 1.0 * kDeg);
  r[335] = 0.5F;
  EXPECT_FLOAT_EQ(sectorMin(v, { 245, 335 }), 0.5F);
  r[335] = 3.0F;
  r[336] = 0.5F;
  r[244] = 0.5F;
  EXPECT_FLOAT_EQ(sectorMin(v, { 245, 335 }), 3.0F);
}

TEST(ScanSectors, Works720And230BeamsAndShiftedAngleMin)
{
  std::vector<float> r720(720, 2.0F);
  ScanView v720 = viewOf(r720, 0.0, 0.5 * kDeg);
  EXPECT_EQ(sectorBeams(v720, { 245, 335 }).size(), 181U);
  r720[2 * 250 + 1] = 0.3F;  // 250.5 degrees
  EXPECT_FLOAT_EQ(sectorMin(v720, { 245, 335 }), 0.3F);

  // 230 beams over the full circle starting at -180 degrees (angle_min != 0).
  const double inc = 2.0 * M_PI / 230.0;
  std::vector<float> r230(230, 2.0F);
  ScanView v230 = viewOf(r230, -M_PI, inc);
  // The beam nearest to -20 degrees (= 340) belongs to the front sector.
  const auto idx = static_cast<std::size_t>(std::lround((-20.0 * kDeg + M_PI) / inc));
  r230[idx] = 0.7F;
  EXPECT_FLOAT_EQ(sectorMin(v230, { -30, 30 }), 0.7F);
  EXPECT_FLOAT_EQ(sectorMin(v230, { 245, 335 }), 2.0F);
  // Beam 0 is at -180 degrees = 180: in none of the sectors above.
  r230[idx] = 2.0F;
  r230[0] = 0.2F;
  EXPECT_FLOAT_EQ(sectorMin(v230, { -30, 30 }), 2.0F);
  EXPECT_FLOAT_EQ(sectorMin(v230, { 135, 225 }), 0.2F);
}

TEST(ScanSectors, NoReturnMeansFreeSpace)
{
  std::vector<float> r(360, 3.0F);
  ScanView v = viewOf(r, 0.0, 1.0 * kDeg);
  r[0] = 0.0F;
  r[1] = std::numeric_limits<float>::quiet_NaN();
  r[2] = std::numeric_limits<float>::infinity();
  r[3] = 0.05F;  // below range_min
  r[4] = 9.0F;   // above range_max
  EXPECT_FLOAT_EQ(sectorMin(v, { 0, 10 }), 3.0F);
  std::vector<float> none(360, 0.0F);
  EXPECT_DOUBLE_EQ(sectorMin(viewOf(none, 0.0, 1.0 * kDeg), { -30, 30 }), 3.5);
}

TEST(ScanSectors, EmptyScanIsFreeAndBadScanThrows)
{
  std::vector<float> none;
  EXPECT_DOUBLE_EQ(sectorMin(viewOf(none, 0.0, 1.0 * kDeg), { 0, 90 }), 3.5);
  std::vector<float> r(10, 1.0F);
  EXPECT_THROW(sectorMin(viewOf(r, 0.0, 0.0), { 0, 90 }), std::invalid_argument);
  EXPECT_THROW(sectorMin(viewOf(r, 0.0, 0.1, 0.1, std::nan("")), { 0, 90 }), std::invalid_argument);
}

const std::vector<Sector> kStateSectors = { { 245, 335 }, { -30, 30 }, { -90, 0 }, { 45, 135 } };

TEST(ScanProblem, ARealScanIsUsableAlsoWithTheWallOutOfRange)
{
  std::vector<float> r(360, 0.0F);  // the LDS-01 driver's "no return"
  for (int i = 250; i < 320; ++i)
  {
    r[static_cast<std::size_t>(i)] = 0.5F;  // only a right wall in range: left and front are free
  }
  EXPECT_EQ(scanProblem(viewOf(r, 0.0, 1.0 * kDeg), kStateSectors, 10), "");
  // 230 beams of a shifted scan cover every sector too.
  std::vector<float> r230(230, 1.0F);
  EXPECT_EQ(scanProblem(viewOf(r230, -M_PI, 2 * M_PI / 230), kStateSectors, 10), "");
}

TEST(ScanProblem, ScansWithoutReturnsAreUnusable)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (float value : { 0.0F, nan, inf, -1.0F, 5.0F /* above range_max */, 0.05F /* below range_min */ })
  {
    std::vector<float> r(360, value);
    EXPECT_NE(scanProblem(viewOf(r, 0.0, 1.0 * kDeg), kStateSectors, 10), "") << "all beams " << value;
    r[100] = 1.0F;  // one return among 360 is not enough either
    EXPECT_NE(scanProblem(viewOf(r, 0.0, 1.0 * kDeg), kStateSectors, 10), "") << "one return, rest " << value;
  }
  std::vector<float> r(360, 0.0F);
  for (int i = 0; i < 10; ++i)
  {
    r[static_cast<std::size_t>(i * 30)] = 1.0F;
  }
  EXPECT_EQ(scanProblem(viewOf(r, 0.0, 1.0 * kDeg), kStateSectors, 10), "") << "exactly min_returns";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, 1.0 * kDeg), kStateSectors, 11), "");
}

TEST(ScanProblem, ScansTooShortToCoverTheSectorsAreUnusable)
{
  std::vector<float> none;
  EXPECT_NE(scanProblem(viewOf(none, 0.0, 1.0 * kDeg), kStateSectors, 1), "");
  std::vector<float> one(1, 1.0F);
  EXPECT_NE(scanProblem(viewOf(one, 0.0, 1.0 * kDeg), kStateSectors, 1), "");
  // 90 beams of 1 degree from straight ahead cover front-left only: no beam on the right.
  std::vector<float> quarter(90, 1.0F);
  const std::string problem = scanProblem(viewOf(quarter, 0.0, 1.0 * kDeg), kStateSectors, 10);
  EXPECT_NE(problem.find("sector [245, 335]"), std::string::npos) << problem;
}

TEST(ScanProblem, BadMetadataIsUnusable)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<float> r(360, 1.0F);
  EXPECT_NE(scanProblem(viewOf(r, nan, 1.0 * kDeg), kStateSectors, 10), "") << "NaN angle_min";
  EXPECT_NE(scanProblem(viewOf(r, inf, 1.0 * kDeg), kStateSectors, 10), "") << "inf angle_min";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, 0.0), kStateSectors, 10), "") << "zero increment";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, -1.0 * kDeg), kStateSectors, 10), "") << "negative increment";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, nan), kStateSectors, 10), "") << "NaN increment";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, 1.0 * kDeg, 0.12, 0.0), kStateSectors, 10), "") << "range_max 0";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, 1.0 * kDeg, 0.12, nan), kStateSectors, 10), "") << "NaN range_max";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, 1.0 * kDeg, 4.0, 3.5), kStateSectors, 10), "") << "range_min > range_max";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, 1.0 * kDeg, -0.1, 3.5), kStateSectors, 10), "") << "negative range_min";
  EXPECT_NE(scanProblem(viewOf(r, 0.0, 1.0 * kDeg, nan, 3.5), kStateSectors, 10), "") << "NaN range_min";
  ScanView no_data = viewOf(r, 0.0, 1.0 * kDeg);
  no_data.ranges = nullptr;
  EXPECT_NE(scanProblem(no_data, kStateSectors, 10), "");
}

// The Waffle Pi's body in the LDS-01's frame: 0.141 m ahead and behind, 0.155 m to each side.
const BodyBox kBody{ -0.141, 0.141, -0.155, 0.155 };

TEST(BodyClearance, MeasuresFromTheBodyNotFromTheScanner)
{
  std::vector<float> r(360, 0.0F);  // no return but where set
  r[0] = 0.20F;                     // straight ahead: 0.059 m beyond the front
  EXPECT_NEAR(bodyClearance(viewOf(r, 0.0, 1.0 * kDeg), kBody), 0.059, 1e-6);
  r[90] = 0.17F;  // to the left: 0.015 m beyond the side, closer than the front return
  EXPECT_NEAR(bodyClearance(viewOf(r, 0.0, 1.0 * kDeg), kBody), 0.015, 1e-6);
  // Beyond a corner the distance is to the corner itself.
  std::vector<float> c(360, 0.0F);
  const double corner = std::atan2(0.155, 0.141);
  c[static_cast<std::size_t>(std::lround(corner / kDeg))] = 0.25F;
  const double a = std::lround(corner / kDeg) * kDeg;
  EXPECT_NEAR(bodyClearance(viewOf(c, 0.0, 1.0 * kDeg), kBody),
              std::hypot(0.25 * std::cos(a) - 0.141, 0.25 * std::sin(a) - 0.155), 1e-6);
}

TEST(BodyClearance, AReturnInsideTheBodyIsZeroAndNoReturnIsInfinite)
{
  std::vector<float> r(360, 0.0F);
  EXPECT_TRUE(std::isinf(bodyClearance(viewOf(r, 0.0, 1.0 * kDeg), kBody)));
  r[180] = 0.13F;  // behind, 0.011 m inside the rear edge (a wall pressed into the body)
  EXPECT_DOUBLE_EQ(bodyClearance(viewOf(r, 0.0, 1.0 * kDeg), kBody), 0.0);
  // NaN, inf and readings below range_min are no return, as for the state.
  std::vector<float> bad(360, std::numeric_limits<float>::quiet_NaN());
  bad[1] = std::numeric_limits<float>::infinity();
  bad[2] = 0.05F;
  EXPECT_TRUE(std::isinf(bodyClearance(viewOf(bad, 0.0, 1.0 * kDeg), kBody)));
}

TEST(BodyClearance, FollowsTheScansOwnAngles)
{
  // 720 beams from -pi: beam 360 points straight ahead.
  std::vector<float> r(720, 0.0F);
  r[360] = 0.16F;
  EXPECT_NEAR(bodyClearance(viewOf(r, -M_PI, 0.5 * kDeg), kBody), 0.019, 1e-6);
  EXPECT_THROW(bodyClearance(viewOf(r, 0.0, 0.0), kBody), std::invalid_argument);
}

TEST(InSector, AgreesWithTheFmodDefinitionOnEveryAngle)
{
  // inSector as it was written with fmod for every wrap; the shortcuts for angles within two turns
  // of 0 must give the same answer everywhere, multiples of 360 and sector bounds included.
  const auto wrap = [](double deg) {
    const double w = std::fmod(deg, 360.0);
    return w < 0.0 ? w + 360.0 : w;
  };
  constexpr double kTol = 5e-7;
  const auto reference = [&](double beam, const Sector& s) {
    const double width = s.to_deg - s.from_deg;
    if (width >= 360.0 - kTol)
      return true;
    const double offset = wrap(beam - s.from_deg + kTol) - kTol;
    return offset <= wrap(width) + kTol;
  };
  const std::vector<Sector> sectors = { { 245, 335 }, { -30, 30 }, { -90, 0 }, { 45, 135 }, { 250, 290 },
                                        { -400, -350 }, { 700, 710 }, { 0, 360 }, { 10, 10 } };
  std::vector<double> beams;
  for (double b = -1500.0; b <= 1500.0; b += 0.37)
    beams.push_back(b);
  for (int k = -4; k <= 4; ++k)
  {
    for (double d : { -1e-9, -5e-7, 0.0, 5e-7, 1e-9 })
    {
      beams.push_back(360.0 * k + d);
      for (const Sector& s : sectors)
      {
        beams.push_back(s.from_deg + 360.0 * k + d);
        beams.push_back(s.to_deg + 360.0 * k + d);
      }
    }
  }
  for (int i = 0; i < 720; ++i)  // a 360-beam scan's angles, from -pi and from 0
  {
    beams.push_back((-M_PI + i * kDeg) * 180.0 / M_PI);
    beams.push_back((i * kDeg) * 180.0 / M_PI);
  }
  beams.push_back(-0.0);
  beams.push_back(std::numeric_limits<double>::quiet_NaN());
  int checked = 0;
  for (const Sector& s : sectors)
  {
    for (double b : beams)
    {
      ASSERT_EQ(inSector(b, s), reference(b, s)) << "beam " << b << " sector [" << s.from_deg << ", " << s.to_deg << "]";
      ++checked;
    }
  }
  EXPECT_GT(checked, 70000);
}

}  // namespace
}  // namespace wallfollow_rl
