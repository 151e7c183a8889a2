// The interface distance field of a label mask against the analytic distance to the curves the
// mask was drawn from (each pixel labelled by its centre): within half a pixel everywhere
// (the staircase of pixel edges is all the labels keep of a curve); pores and the image edge are
// no interfaces; a mask without two touching materials has no field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>

#include "tbc/core/packing.hpp"
#include "tbc/image/label_mask.hpp"

namespace {

constexpr double kPixel = 1e-7;  // [m]

/// A rows x cols mask whose pixel (row from the top r, column c) takes label_of(x, y) at its centre.
tbc::LabelMask draw_mask(int rows, int cols, const std::function<std::uint8_t(double, double)>& label_of) {
  tbc::LabelMask m;
  m.labels = cv::Mat(rows, cols, CV_8UC1);
  m.pixel_size = kPixel;
  m.source = "drawn";
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.labels.at<std::uint8_t>(r, c) = label_of((c + 0.5) * kPixel, (rows - 0.5 - r) * kPixel);
  return m;
}

struct Errors {
  double max = 0, mean = 0;
};

/// Field against `exact` at random points of the pixel centres' hull, in pixels.
Errors compare(const tbc::InterfaceDistanceField& f, const tbc::LabelMask& m, const std::function<double(double, double)>& exact,
               int points = 4000) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0.5 * kPixel, (m.width() - 0.5) * kPixel), uy(0.5 * kPixel, (m.height() - 0.5) * kPixel);
  Errors e;
  for (int i = 0; i < points; ++i) {
    const double x = ux(rng), y = uy(rng), err = std::abs(f.at(x, y) - exact(x, y)) / kPixel;
    e.max = std::max(e.max, err);
    e.mean += err / points;
  }
  return e;
}

/// Distance to y = y0 + a cos(2 pi x / L) by dense sampling over one wavelength either side.
double curve_distance(double x, double y, double y0, double a, double L) {
  double best = INFINITY;
  for (int i = 0; i <= 4000; ++i) {
    const double t = x - L + 2 * L * i / 4000.0;
    best = std::min(best, std::hypot(t - x, y0 + a * std::cos(2 * std::numbers::pi * t / L) - y));
  }
  return best;
}

}  // namespace

// BC below y = 20.3 px, TC above (a direct BC/TC interface), a pore in the BC away from it: the
// distance is |y - y0| within half a pixel (the staircase lies between two rows of centres); the
// pore's edges and the image's bottom edge do not pull the distance down.
TEST(InterfaceDistance, StraightInterfaceWithinHalfAPixel) {
  const double y0 = 20.3 * kPixel;
  const auto m = draw_mask(64, 48, [&](double x, double y) {
    if (std::hypot(x - 24 * kPixel, y - 8 * kPixel) < 4 * kPixel) return std::uint8_t(tbc::kPore);
    return std::uint8_t(y < y0 ? tbc::kBondCoat : tbc::kTopCoat);
  });
  const auto f = tbc::interface_distance_field(m);
  EXPECT_EQ(f.interfaces, 48);  // one pixel edge per column
  const auto e = compare(f, m, [&](double, double y) { return std::abs(y - y0); });
  std::printf("straight: max %.3f px, mean %.3f px\n", e.max, e.mean);
  EXPECT_LE(e.max, 0.5);  // 0.3 px: the crossings sit at y = 20 px, midway between two rows of centres
  // In the pore and at the bottom edge: still the distance to the interface.
  EXPECT_NEAR(f.at(24 * kPixel, 8 * kPixel), 12.3 * kPixel, 0.5 * kPixel);
  EXPECT_NEAR(f.at(3 * kPixel, 0.5 * kPixel), 19.8 * kPixel, 0.5 * kPixel);
}

// Three layers as in the reference cell (BC / TGO / TC between two cosines 12 px apart, amplitude
// 10 px over a 64 px wavelength, slopes up to 45 degrees): within half a pixel of the nearer curve.
TEST(InterfaceDistance, SinusoidalLayersWithinHalfAPixel) {
  const double y1 = 40 * kPixel, a = 10 * kPixel, L = 64 * kPixel, gap = 12 * kPixel;
  auto below = [&](double x, double y, double y0) { return y < y0 + a * std::cos(2 * std::numbers::pi * x / L); };
  const auto m = draw_mask(100, 64, [&](double x, double y) {
    return std::uint8_t(below(x, y, y1) ? tbc::kBondCoat : below(x, y, y1 + gap) ? tbc::kOxide : tbc::kTopCoat);
  });
  const auto f = tbc::interface_distance_field(m);
  ASSERT_GT(f.interfaces, 128);
  const auto e = compare(
      f, m, [&](double x, double y) { return std::min(curve_distance(x, y, y1, a, L), curve_distance(x, y, y1 + gap, a, L)); },
      1500);
  std::printf("sinusoidal: max %.3f px, mean %.3f px\n", e.max, e.mean);
  EXPECT_LE(e.max, 0.5);
  EXPECT_LT(e.mean, 0.3);
}

// BC with pores only, or one material: no interface, no field.
TEST(InterfaceDistance, OneMaterialHasNone) {
  const auto m = draw_mask(20, 20, [](double, double y) { return std::uint8_t(y < 10 * kPixel ? tbc::kBondCoat : tbc::kPore); });
  const auto f = tbc::interface_distance_field(m);
  EXPECT_EQ(f.interfaces, 0);
  EXPECT_TRUE(f.distance.empty());
}
