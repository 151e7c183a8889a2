// PiecewiseLinear: interpolation against hand values, hold at the ends, constants, bad input.
#include <gtest/gtest.h>

#include <stdexcept>

#include "tbc/materials/piecewise_linear.hpp"

namespace {

TEST(PiecewiseLinear, InterpolatesBetweenPoints) {
  const tbc::PiecewiseLinear f({25, 400, 800}, {183, 152, 109});
  // Hand values: 183 + (212.5 - 25) / 375 * (152 - 183) = 167.5; 152 + 0.5 * (109 - 152) = 130.5.
  // Tolerance 1e-12 relative: two flops of rounding.
  EXPECT_NEAR(f(212.5), 167.5, 167.5 * 1e-12);
  EXPECT_NEAR(f(600.0), 130.5, 130.5 * 1e-12);
  EXPECT_DOUBLE_EQ(f(400.0), 152.0);  // exactly at a data point
}

TEST(PiecewiseLinear, HoldsEndValuesOutsideTheData) {
  const tbc::PiecewiseLinear f({100, 900}, {10.34, 16.0});
  EXPECT_DOUBLE_EQ(f(25.0), 10.34);
  EXPECT_DOUBLE_EQ(f(-50.0), 10.34);
  EXPECT_DOUBLE_EQ(f(1100.0), 16.0);
  EXPECT_TRUE(f.out_of_range(25.0));
  EXPECT_TRUE(f.out_of_range(1100.0));
  EXPECT_FALSE(f.out_of_range(100.0));
  EXPECT_FALSE(f.out_of_range(900.0));
}

TEST(PiecewiseLinear, ConstantHasNoRange) {
  const tbc::PiecewiseLinear c(0.3);
  EXPECT_TRUE(c.is_constant());
  EXPECT_DOUBLE_EQ(c(-200.0), 0.3);
  EXPECT_DOUBLE_EQ(c(5000.0), 0.3);
  EXPECT_FALSE(c.out_of_range(5000.0));
  const tbc::PiecewiseLinear one({700}, {2.0});  // a single tabulated point holds everywhere
  EXPECT_DOUBLE_EQ(one(25.0), 2.0);
  EXPECT_TRUE(one.out_of_range(25.0));
}

TEST(PiecewiseLinear, RefusesBadPoints) {
  EXPECT_THROW(tbc::PiecewiseLinear({25, 25}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(tbc::PiecewiseLinear({400, 25}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(tbc::PiecewiseLinear({25, 400}, {1}), std::invalid_argument);
  EXPECT_THROW(tbc::PiecewiseLinear({}, {}), std::invalid_argument);
}

}  // namespace
