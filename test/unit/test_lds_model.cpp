#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "wallfollow_rl/gaussian.hpp"
#include "wallfollow_rl/lds_model.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSigmaTolerance = 1e-12;
constexpr int kSamples = 40000;
// Sample mean within 4 standard errors; sample std. dev. within 3 % (about 4 of its standard errors).
constexpr double kMeanErrors = 4.0;
constexpr double kStdRelTolerance = 0.03;

LdsConfig noiseless()
{
  LdsConfig c;
  c.noise = false;
  return c;
}

TEST(LdsModel, SigmaFollowsTheDatasheetAt3Sigma)
{
  const LdsModel lds(LdsConfig{});
  EXPECT_NEAR(lds.sigma(0.3), 0.005, kSigmaTolerance);             // 15 mm / 3
  EXPECT_NEAR(lds.sigma(2.0), 0.05 * 2.0 / 3.0, kSigmaTolerance);  // 5 % / 3
  LdsConfig one_sigma;
  one_sigma.accuracy_sigmas = 1.0;
  EXPECT_NEAR(LdsModel(one_sigma).sigma(0.3), 0.015, kSigmaTolerance);
}

TEST(LdsModel, ClipsToRangeAndReportsNoReturnAsZero)
{
  LdsModel lds(noiseless());
  std::vector<float> out;
  lds.measure({ 1.25, 0.05, 3.6, kInf, 0.12, 3.5 }, out);
  ASSERT_EQ(out.size(), 6U);
  EXPECT_EQ(out[0], 1.25F);
  EXPECT_EQ(out[1], 0.0F);  // closer than range_min
  EXPECT_EQ(out[2], 0.0F);  // beyond range_max
  EXPECT_EQ(out[3], 0.0F);  // nothing hit
  EXPECT_EQ(out[4], 0.12F);
  EXPECT_EQ(out[5], 3.5F);
}

TEST(LdsModel, NoReturnAsInfinityByOption)
{
  LdsConfig c = noiseless();
  c.no_return = NoReturn::kInfinity;
  LdsModel lds(c);
  std::vector<float> out;
  lds.measure({ kInf, 0.01, 2.0 }, out);
  EXPECT_TRUE(std::isinf(out[0]));
  EXPECT_TRUE(std::isinf(out[1]));
  EXPECT_EQ(out[2], 2.0F);
}

void expectNoiseStatistics(double range)
{
  LdsConfig c;
  c.seed = 7;
  LdsModel lds(c);
  const std::vector<double> exact(kSamples, range);
  std::vector<float> out;
  lds.measure(exact, out);
  double sum = 0.0;
  double sq = 0.0;
  for (float v : out)
  {
    ASSERT_GT(v, 0.0F);
    sum += v;
    sq += static_cast<double>(v) * v;
  }
  const double mean = sum / kSamples;
  const double sd = std::sqrt(sq / kSamples - mean * mean);
  const double sigma = lds.sigma(range);
  EXPECT_NEAR(mean, range, kMeanErrors * sigma / std::sqrt(static_cast<double>(kSamples))) << "range " << range;
  EXPECT_NEAR(sd, sigma, kStdRelTolerance * sigma) << "range " << range;
}

TEST(LdsModel, NoiseStatisticsNearAndFar)
{
  expectNoiseStatistics(0.3);
  expectNoiseStatistics(2.0);
}

TEST(LdsModel, SeededNoiseRepeats)
{
  LdsConfig c;
  c.seed = 11;
  LdsModel a(c);
  LdsModel b(c);
  c.seed = 12;
  LdsModel other(c);
  const std::vector<double> exact(360, 1.0);
  std::vector<float> ra, rb, ro;
  a.measure(exact, ra);
  b.measure(exact, rb);
  other.measure(exact, ro);
  EXPECT_EQ(ra, rb);
  EXPECT_NE(ra, ro);
  a.reseed(11);
  a.measure(exact, rb);
  EXPECT_EQ(ra, rb);
}

TEST(LdsModel, RejectsBadConfig)
{
  LdsConfig c;
  c.range_max = 0.1;
  EXPECT_THROW(LdsModel{ c }, std::invalid_argument);
  c = LdsConfig{};
  c.accuracy_sigmas = 0.0;
  EXPECT_THROW(LdsModel{ c }, std::invalid_argument);
}

TEST(LdsModel, DropoutShareIsWithinToleranceSeededAndLeavesTheNoiseAlone)
{
  constexpr int kScans = 100;
  constexpr double kShare = 0.05;
  // Binomial over 36,000 beams: standard error 0.0011; 4 of them.
  constexpr double kShareTolerance = 0.0046;
  LdsConfig c;
  c.seed = 11;
  c.dropout = kShare;
  LdsModel a(c);
  LdsModel b(c);
  c.seed = 12;
  LdsModel other(c);
  c.seed = 11;
  c.dropout = 0.0;
  LdsModel none(c);
  const std::vector<double> exact(360, 1.0);
  std::vector<float> ra, rb, ro, rn;
  int dropped = 0;
  int beams = 0;
  bool patterns_differ = false;
  for (int scan = 0; scan < kScans; ++scan)
  {
    a.measure(exact, ra);
    b.measure(exact, rb);
    other.measure(exact, ro);
    none.measure(exact, rn);
    ASSERT_EQ(ra, rb);
    for (std::size_t i = 0; i < ra.size(); ++i)
    {
      ++beams;
      if (ra[i] == 0.0F)
      {
        ++dropped;
      }
      else
      {
        // A beam that did not drop out reads what it reads without dropouts.
        ASSERT_EQ(ra[i], rn[i]) << "scan " << scan << " beam " << i;
      }
      patterns_differ = patterns_differ || ((ra[i] == 0.0F) != (ro[i] == 0.0F));
    }
  }
  EXPECT_NEAR(static_cast<double>(dropped) / beams, kShare, kShareTolerance);
  EXPECT_TRUE(patterns_differ);
  c.no_return = NoReturn::kInfinity;
  c.dropout = 1.0;
  LdsModel all(c);
  all.measure(exact, ra);
  for (float r : ra)
  {
    ASSERT_TRUE(std::isinf(r));
  }
}

TEST(LdsModel, RejectsADropoutOutsideAShare)
{
  LdsConfig c;
  c.dropout = -0.1;
  EXPECT_THROW(LdsModel{ c }, std::invalid_argument);
  c.dropout = 1.1;
  EXPECT_THROW(LdsModel{ c }, std::invalid_argument);
  LdsModel lds(LdsConfig{});
  EXPECT_THROW(lds.setDropout(2.0), std::invalid_argument);
  EXPECT_EQ(lds.config().dropout, 0.0);
}

TEST(Gaussian, StandardNormalAndUniform)
{
  Gaussian g(3);
  double sum = 0.0;
  double sq = 0.0;
  double usum = 0.0;
  for (int i = 0; i < kSamples; ++i)
  {
    const double z = g.normal();
    sum += z;
    sq += z * z;
    const double u = g.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    usum += u;
  }
  EXPECT_NEAR(sum / kSamples, 0.0, kMeanErrors / std::sqrt(static_cast<double>(kSamples)));
  EXPECT_NEAR(sq / kSamples, 1.0, 0.03);
  EXPECT_NEAR(usum / kSamples, 0.5, kMeanErrors * std::sqrt(1.0 / 12.0 / kSamples));
}

}  // namespace
}  // namespace wallfollow_rl
