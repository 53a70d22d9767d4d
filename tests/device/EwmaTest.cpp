#include "turmell/device/Ewma.h"

#include <gtest/gtest.h>

#include <cmath>

namespace turmell::device {
namespace {

TEST(Ewma, FirstSampleStartsTheFilter) {
  Ewma f(0.25);
  EXPECT_FALSE(f.primed());
  EXPECT_DOUBLE_EQ(f.update(100.0), 100.0);
  EXPECT_TRUE(f.primed());
}

TEST(Ewma, FollowsTheRecurrence) {
  Ewma f(0.25);
  double y = 0.0;
  const double samples[] = {10.0, 20.0, 20.0, 5.0, 7.5, 1000.0};
  for (std::size_t k = 0; k < std::size(samples); ++k) {
    y = k == 0 ? samples[0] : 0.25 * samples[k] + 0.75 * y;
    EXPECT_NEAR(f.update(samples[k]), y, 1e-12) << "sample " << k;
  }
}

TEST(Ewma, StepResponseApproachesTheStepGeometrically) {
  const double alpha = 0.1;
  Ewma f(alpha);
  f.update(0.0);
  double last = 0.0;
  for (int k = 1; k <= 50; ++k) {
    last = f.update(1.0);
    EXPECT_NEAR(last, 1.0 - std::pow(1.0 - alpha, k), 1e-12);
  }
}

TEST(Ewma, AlphaOnePassesSamplesThroughAndResetRestarts) {
  Ewma f(1.0);
  f.update(3.0);
  EXPECT_DOUBLE_EQ(f.update(-8.0), -8.0);
  Ewma g(0.5);
  g.update(0.0);
  g.update(10.0);
  g.reset();
  EXPECT_DOUBLE_EQ(g.update(42.0), 42.0);
}

TEST(WireCountsFilter, FiltersEachChannelIndependently) {
  WireCountsFilter filter(0.5);
  WireCounts a{};
  WireCounts b{};
  for (int i = 0; i < kSensorCount; ++i) {
    a[static_cast<std::size_t>(i)] = 100.0 * i;
    b[static_cast<std::size_t>(i)] = 100.0 * i + 10.0 * (i + 1);
  }
  filter.update(a);
  const WireCounts out = filter.update(b);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_DOUBLE_EQ(out[i], 0.5 * (a[i] + b[i]));
}

}  // namespace
}  // namespace turmell::device
