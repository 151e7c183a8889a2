// Stress recovery at a point (tbc/lattice/stress_recovery.hpp): exact on the polynomials it fits,
// symmetric across symmetry lines, layer-bounded, and a standard error that matches the scatter of
// the estimate over independent noise draws.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tbc/lattice/stress_recovery.hpp"

namespace tbc {
namespace {

/// Random points in [0, W] x [0, H] with radii around r (a stand-in for a packing's centres).
struct Cloud {
  std::vector<double> x, y, r;
  std::vector<std::uint8_t> label;
  Cloud(std::size_t n, double W, double H, double r0, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0, W), uy(0, H), ur(0.7 * r0, 1.3 * r0);
    for (std::size_t i = 0; i < n; ++i) x.push_back(ux(rng)), y.push_back(uy(rng)), r.push_back(ur(rng)), label.push_back(1);
  }
};

TEST(StressRecovery, LinearFitIsExactOnAnAffineField) {
  const Cloud c(4000, 10, 10, 0.08, 1);
  std::vector<double> s(c.x.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = 3.0 + 2.0 * c.x[i] - 5.0 * c.y[i];
  // a point near the edge: the disc is cut, the mean is biased, the fit is not
  const PointRecovery fit(0.2, 5.0, 0.8, RecoveryFit::kLinear, 1, c.x, c.y, c.r, c.label, {}, 0.08);
  const PointRecovery mean(0.2, 5.0, 0.8, RecoveryFit::kMean, 1, c.x, c.y, c.r, c.label, {}, 0.08);
  const double exact = 3.0 + 2.0 * 0.2 - 5.0 * 5.0;
  EXPECT_NEAR(fit.evaluate(s, false).value, exact, 1e-10);
  EXPECT_GT(std::abs(mean.evaluate(s, false).value - exact), 0.1);  // the cut disc's mean is off
  EXPECT_EQ(fit.degree(), RecoveryFit::kLinear);
}

TEST(StressRecovery, QuadraticFitIsExactOnAQuadraticField) {
  const Cloud c(4000, 10, 10, 0.08, 2);
  std::vector<double> s(c.x.size());
  auto f = [](double x, double y) { return 1.0 + x - y + 0.5 * x * x - 0.3 * x * y + 2.0 * y * y; };
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = f(c.x[i], c.y[i]);
  const PointRecovery fit(4.0, 6.0, 1.0, RecoveryFit::kQuadratic, 1, c.x, c.y, c.r, c.label, {}, 0.08);
  EXPECT_NEAR(fit.evaluate(s, false).value, f(4.0, 6.0), 1e-9);
}

TEST(StressRecovery, SymmetryLineGivesTheParityOfTheComponent) {
  // Body x >= 0 with a symmetry line at x = 0. Even field s = 1 + x^2 (+ y): on the line the fit of
  // the mirrored samples has no spurious slope. Odd field (shear) s = x: zero on the line, exactly.
  const Cloud c(4000, 10, 10, 0.08, 3);
  std::vector<double> even(c.x.size()), odd(c.x.size());
  for (std::size_t i = 0; i < even.size(); ++i) even[i] = 1.0 + 0.1 * c.y[i] + c.x[i] * c.x[i], odd[i] = 4.0 * c.x[i];
  const std::vector<SymmetryLine> lines = {{0, 0.0}};
  const PointRecovery fit(0.0, 5.0, 0.8, RecoveryFit::kLinear, 1, c.x, c.y, c.r, c.label, lines, 0.08);
  EXPECT_NEAR(fit.evaluate(odd, true).value, 0.0, 1e-12);
  // the even field's linear fit over the mirrored disc: c0 = weighted mean of 1 + 0.1 y + x^2 over
  // the full disc, close to 1.5 + mean x^2 (small): far below the one-sided slope bias
  EXPECT_NEAR(fit.evaluate(even, false).value, 1.5 + 0.125 * 0.8 * 0.8, 0.03);  // E_w[x^2] = R^2 / 8 for this window
  // without the line the odd field on the edge reads the half-disc's mean, far from zero
  const PointRecovery one_sided(0.0, 5.0, 0.8, RecoveryFit::kMean, 1, c.x, c.y, c.r, c.label, {}, 0.08);
  EXPECT_GT(one_sided.evaluate(odd, true).value, 0.5);
}

TEST(StressRecovery, FitStopsAtTheLayer) {
  Cloud c(4000, 10, 10, 0.08, 4);
  std::vector<double> s(c.x.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    c.label[i] = c.y[i] < 5.0 ? 1 : 2;
    s[i] = c.label[i] == 1 ? 10.0 + c.y[i] : -100.0;  // a jump at the layer boundary y = 5
  }
  const PointRecovery fit(5.0, 4.9, 1.0, RecoveryFit::kLinear, 1, c.x, c.y, c.r, c.label, {}, 0.08);
  EXPECT_NEAR(fit.evaluate(s, false).value, 14.9, 1e-9);
}

TEST(StressRecovery, StandardErrorMatchesTheScatterOfTheEstimate) {
  // Independent noise of unit variance: over many draws the estimates scatter by the standard error
  // the fit states (within 15 %: 400 draws give the scatter to about 4 %).
  const Cloud c(3000, 10, 10, 0.08, 5);
  const PointRecovery fit(5.0, 5.0, 1.0, RecoveryFit::kLinear, 1, c.x, c.y, c.r, c.label, {}, 0.08);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0, 1);
  double sum = 0, sum2 = 0, se = 0;
  const int draws = 400;
  std::vector<double> s(c.x.size());
  for (int d = 0; d < draws; ++d) {
    for (auto& v : s) v = noise(rng);
    const RecoveredValue v = fit.evaluate(s, false);
    sum += v.value, sum2 += v.value * v.value, se += v.standard_error / draws;
  }
  const double sd = std::sqrt(sum2 / draws - (sum / draws) * (sum / draws));
  EXPECT_NEAR(se / sd, 1.0, 0.15);
}

TEST(StressRecovery, CorrelatedNoiseWidensTheStandardError) {
  // Noise shared by near pairs (a particle's value = mean of its own and its neighbours' draws):
  // the plain residual scatter over sqrt(n) understates the error; the correlated one does not
  // (within 30 %; the model keeps only near-pair covariance).
  const Cloud c(3000, 10, 10, 0.08, 6);
  const PointRecovery fit(5.0, 5.0, 1.0, RecoveryFit::kMean, 1, c.x, c.y, c.r, c.label, {}, 0.08);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise(0, 1);
  const double near = kNeighbourDistance * 0.08 * 0.6;  // inside the near-pair distance
  // neighbour lists once
  std::vector<std::vector<std::size_t>> nb(c.x.size());
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (std::hypot(c.x[i] - 5, c.y[i] - 5) < 1.3)
      for (std::size_t j = 0; j < c.x.size(); ++j)
        if (std::hypot(c.x[i] - c.x[j], c.y[i] - c.y[j]) < near) nb[i].push_back(j);
  double sum = 0, sum2 = 0, se = 0, naive = 0;
  const int draws = 300;
  std::vector<double> z(c.x.size()), s(c.x.size());
  for (int d = 0; d < draws; ++d) {
    for (auto& v : z) v = noise(rng);
    for (std::size_t i = 0; i < s.size(); ++i) {
      double m = 0;
      for (auto j : nb[i]) m += z[j];
      s[i] = nb[i].empty() ? z[i] : m / double(nb[i].size());
    }
    const RecoveredValue v = fit.evaluate(s, false);
    sum += v.value, sum2 += v.value * v.value, se += v.standard_error / draws;
    naive += v.scatter / std::sqrt(double(fit.particles())) / draws;
  }
  const double sd = std::sqrt(sum2 / draws - (sum / draws) * (sum / draws));
  EXPECT_LT(naive / sd, 0.8);  // the plain form understates it
  EXPECT_NEAR(se / sd, 1.0, 0.3);
}

}  // namespace
}  // namespace tbc
