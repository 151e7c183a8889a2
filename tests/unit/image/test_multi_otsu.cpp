// Multi-level Otsu: exact optimum against brute force, agreement with OpenCV's two-class Otsu,
// thresholds between the modes of a three-mode image, and refusal of too few grey levels.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "tbc/core/errors.hpp"
#include "tbc/image/multi_otsu.hpp"

namespace {

/// Between-class variance of a split of `h` at thresholds t1 < t2 (classes v <= t1, t1 < v <= t2, rest).
double between_variance(const std::vector<double>& h, int t1, int t2) {
  double n = 0, mu = 0;
  for (std::size_t v = 0; v < h.size(); ++v) n += h[v], mu += v * h[v];
  mu /= n;
  double w[3] = {0, 0, 0}, s[3] = {0, 0, 0};
  for (int v = 0; v < static_cast<int>(h.size()); ++v) {
    const int k = v <= t1 ? 0 : (v <= t2 ? 1 : 2);
    w[k] += h[v] / n;
    s[k] += v * h[v] / n;
  }
  double sb = 0;
  for (int k = 0; k < 3; ++k)
    if (w[k] > 0) sb += w[k] * (s[k] / w[k] - mu) * (s[k] / w[k] - mu);
  return sb;
}

TEST(MultiOtsu, ThreeClassesMatchBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 100);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> h(64);
    for (double& x : h) x = u(rng);
    double best = -1;
    int b1 = 0, b2 = 0;
    for (int t1 = 0; t1 < 63; ++t1)
      for (int t2 = t1 + 1; t2 < 63; ++t2) {
        const double v = between_variance(h, t1, t2);
        if (v > best + 1e-12) best = v, b1 = t1, b2 = t2;
      }
    const auto r = tbc::multi_otsu(h, 3);
    ASSERT_EQ(r.thresholds.size(), 2u);
    // Exact optimum: same variance to round-off (1e-9 relative), same thresholds.
    EXPECT_NEAR(r.between_variance, best, 1e-9 * best);
    EXPECT_EQ(r.thresholds[0], b1);
    EXPECT_EQ(r.thresholds[1], b2);
  }
}

TEST(MultiOtsu, TwoClassesAgreeWithOpenCv) {
  cv::Mat img(128, 128, CV_8UC1);
  cv::RNG rng(5);
  rng.fill(img(cv::Rect(0, 0, 128, 64)), cv::RNG::NORMAL, 70, 15);
  rng.fill(img(cv::Rect(0, 64, 128, 64)), cv::RNG::NORMAL, 170, 20);
  cv::Mat dummy;
  const double t_cv = cv::threshold(img, dummy, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const auto r = tbc::multi_otsu(img, 2);
  // OpenCV breaks ties differently in flat histogram stretches: allow 1 grey level.
  EXPECT_NEAR(r.thresholds[0], t_cv, 1.0);
}

TEST(MultiOtsu, FourModesGiveThresholdsBetweenThem) {
  cv::Mat img(200, 100, CV_8UC1);
  cv::RNG rng(9);
  const double means[4] = {30, 90, 150, 210};
  for (int k = 0; k < 4; ++k) rng.fill(img(cv::Rect(0, 50 * k, 100, 50)), cv::RNG::NORMAL, means[k], 6);
  const auto r = tbc::multi_otsu(img, 4);
  ASSERT_EQ(r.thresholds.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    // Modes 60 apart with sigma 6 leave an empty gap; the threshold goes to its middle: within 5
    // levels of the midpoint.
    EXPECT_NEAR(r.thresholds[k], 0.5 * (means[k] + means[k + 1]), 5.0);
    EXPECT_NEAR(r.class_means[k], means[k], 1.0);
    EXPECT_NEAR(r.class_shares[k], 0.25, 0.01);
  }
  EXPECT_EQ(tbc::otsu_class(r, 0), 0);
  EXPECT_EQ(tbc::otsu_class(r, 255), 3);
}

TEST(MultiOtsu, RefusesTooFewGreyLevels) {
  cv::Mat flat(16, 16, CV_8UC1, cv::Scalar(100));
  EXPECT_THROW(tbc::multi_otsu(flat, 2), tbc::InputError);
  EXPECT_THROW(tbc::multi_otsu(std::vector<double>{1, 1, 1}, 1), tbc::InputError);
  EXPECT_NO_THROW(tbc::multi_otsu(std::vector<double>{1, 0, 1}, 2));
}

}  // namespace
