// The scalar functions the filter's rotation vector stands on, against their definitions in
// double.
#include "suitkf/estimator/scalar_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "suitkf/estimator/fixed_point.hpp"

namespace suitkf {
namespace {

// Every direction of the first quadrant (4097 angles, both octants and the reduction's
// boundary at tan(pi/8)), at radii from 1e-30 to 1e30: within 2 float ulps of pi/2 (2.4e-7 rad)
// of the double atan2 of the same float arguments.
TEST(Atan2FirstQuadrant, FloatIsWithinTwoUlpsOfTheDoubleAtan2) {
  double worst = 0.0;
  for (double radius : {1e-30, 1e-3, 1.0, 7.5, 1e30}) {
    for (int k = 0; k <= 4096; ++k) {
      const double angle = 0.5 * M_PI * k / 4096.0;
      const float y = static_cast<float>(radius * std::sin(angle));
      const float x = static_cast<float>(radius * std::cos(angle));
      const double truth = std::atan2(static_cast<double>(y), static_cast<double>(x));
      const double got = math::atan2_first_quadrant(y, x);
      worst = std::max(worst, std::abs(got - truth));
    }
  }
  const float tan_eighth = std::tan(static_cast<float>(M_PI / 8));
  for (float t : {std::nextafter(tan_eighth, 0.0f), tan_eighth, std::nextafter(tan_eighth, 1.0f)}) {
    worst = std::max(worst, std::abs(math::atan2_first_quadrant(t, 1.0f) - std::atan(double(t))));
  }
  RecordProperty("worst_rad", std::to_string(worst));
  EXPECT_LT(worst, 2.4e-7);
}

TEST(Atan2FirstQuadrant, TheAxesTheOriginAndNaN) {
  EXPECT_EQ(math::atan2_first_quadrant(0.0f, 1.0f), 0.0f);
  EXPECT_FLOAT_EQ(math::atan2_first_quadrant(1.0f, 0.0f), static_cast<float>(M_PI / 2));
  EXPECT_FLOAT_EQ(math::atan2_first_quadrant(2.0f, 2.0f), static_cast<float>(M_PI / 4));
  EXPECT_EQ(math::atan2_first_quadrant(0.0f, 0.0f), 0.0f);
  EXPECT_TRUE(
      std::isnan(math::atan2_first_quadrant(std::numeric_limits<float>::quiet_NaN(), 1.0f)));
  EXPECT_TRUE(
      std::isnan(math::atan2_first_quadrant(1.0f, std::numeric_limits<float>::quiet_NaN())));
}

// Double and fixed point keep their own atan2 (std's and the CORDIC).
TEST(Atan2FirstQuadrant, DoubleAndFixedPointAreTheirOwnAtan2) {
  EXPECT_EQ(math::atan2_first_quadrant(0.3, 0.9), std::atan2(0.3, 0.9));
  const Fixed32 y(0.3), x(0.9);
  EXPECT_EQ(math::atan2_first_quadrant(y, x).raw(), atan2(y, x).raw());
}

}  // namespace
}  // namespace suitkf
