#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Ewma.h"

using turmell::firmware::Ewma;

// The fixed-point filter follows y_k = α x_k + (1 − α) y_{k−1} computed in double to within
// its output resolution (1/64 count) plus the accumulated rounding toward −∞ (below 1/4096
// count per step, settling at a bounded offset).
TEST(Ewma, TracksTheFloatingPointFilterForEveryAlpha) {
  std::mt19937 rng(3);
  for (const int alpha_q8 : {1, 2, 16, 64, 100, 200, 255, 256}) {
    Ewma f;
    double y = 0.0;
    const double alpha = alpha_q8 / 256.0;
    for (int k = 0; k < 5000; ++k) {
      const std::uint16_t x = static_cast<std::uint16_t>(500 + rng() % 200);
      y = (k == 0) ? x : alpha * x + (1.0 - alpha) * y;
      const double out = f.update(x, static_cast<std::uint16_t>(alpha_q8)) / 64.0;
      ASSERT_NEAR(out, y, 1.0 / 64 + 256.0 / alpha_q8 / 4096.0) << alpha_q8 << " @" << k;
    }
  }
}

TEST(Ewma, PassesRawCountsThroughAtAlphaOne) {
  Ewma f;
  for (const std::uint16_t x : {0, 1023, 17, 512, 1023, 0}) EXPECT_EQ(f.update(x, 256), x * 64);
}

TEST(Ewma, StartsAtTheFirstSampleAndHandlesTheFullRange) {
  Ewma f;
  EXPECT_EQ(f.update(1023, 8), 1023 * 64);
  for (int k = 0; k < 20000; ++k) f.update(0, 8);
  EXPECT_LE(f.update(0, 8), 1);
  for (int k = 0; k < 20000; ++k) f.update(1023, 8);
  EXPECT_GE(f.update(1023, 8), 1023 * 64 - 1);
}

TEST(Ewma, StepResponseReachesHalfAfterTheExpectedSamples) {
  // For α = 1/4, y_k = 1 − (3/4)^k of a unit step: half after k = ln 2 / ln(4/3) ≈ 2.41.
  Ewma f;
  f.update(0, 64);
  const double y1 = f.update(1000, 64) / 64.0;
  const double y2 = f.update(1000, 64) / 64.0;
  const double y3 = f.update(1000, 64) / 64.0;
  EXPECT_NEAR(y1, 250.0, 0.05);
  EXPECT_NEAR(y2, 437.5, 0.05);
  EXPECT_NEAR(y3, 578.125, 0.05);
}
