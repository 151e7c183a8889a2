// HaloSmoothing (norton_creep stress_smoothing = "halo"): the algebra the creep update's stability
// and consistency rest on, on a two-layer packing with Laguerre areas (halo_smoothing.hpp):
// rows sum to one (a uniform stress stays uniform), the Omega-weighted total is kept, S is
// self-adjoint in the Omega-weighted product (so S dg S is positive semi-definite), and no value
// crosses a layer interface. Tolerances: round-off of sums over ~20 terms (1e-12 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "effects_test_util.hpp"
#include "norton_creep/halo_smoothing.hpp"

namespace {
using namespace tbc;

struct TwoLayers {
  Lattice lat;
  std::vector<double> omega;
  TwoLayers() {
    const Packing pk = test::rectangle_packing(1e-5, 6e-6, 800, 11, 3e-6);
    lat = build_lattice(pk, {{kBondCoat, {100e9, 0.5, 1.0}}, {kTopCoat, {50e9, 0.5, 1.0}}});
    omega = particle_volumes(lat, ParticleVolume::kLaguerreCell);
  }
  double dot(const std::vector<double>& a, const std::vector<double>& b) const {
    double s = 0;
    for (std::size_t p = 0; p < a.size(); ++p) s += omega[p] * a[p] * b[p];
    return s;
  }
};

std::vector<double> random_field(std::size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> v(n);
  for (auto& x : v) x = u(g);
  return v;
}

TEST(HaloSmoothing, UniformStaysUniformTotalKeptSelfAdjoint) {
  TwoLayers t;
  HaloSmoothing s(t.lat, 4.0);
  s.update(t.lat, t.omega);
  const std::size_t n = t.lat.particles();
  EXPECT_GT(s.mean_halo_size(), 8.0);  // a halo of 4 mean radii holds ~ 4^2 phi ~ 13 particles
  std::vector<double> one(n, 1.0), out;
  s.apply(one, out);
  for (std::size_t p = 0; p < n; ++p) ASSERT_NEAR(out[p], 1.0, 1e-12) << "particle " << p;
  const auto a = random_field(n, 1), b = random_field(n, 2);
  std::vector<double> sa, sb;
  s.apply(a, sa);
  s.apply(b, sb);
  const double total = t.dot(a, one);
  EXPECT_NEAR(t.dot(sa, one), total, 1e-12 * t.dot(a, a));
  EXPECT_NEAR(t.dot(sa, b), t.dot(a, sb), 1e-12 * std::sqrt(t.dot(a, a) * t.dot(b, b)));
  // It smooths: the scatter of a random field drops by well over half.
  EXPECT_LT(t.dot(sa, sa), 0.25 * t.dot(a, a));
}

// The stress components smoothed in one pass (apply_interleaved, the creep law's path) are the
// same sums, in the same order, as each component smoothed alone: equal bit for bit.
TEST(HaloSmoothing, InterleavedComponentsEqualEachAlone) {
  TwoLayers t;
  HaloSmoothing s(t.lat, 4.0);
  s.update(t.lat, t.omega);
  const std::size_t n = t.lat.particles();
  for (std::size_t fields : {std::size_t(3), std::size_t(4)}) {
    std::vector<std::vector<double>> alone(fields);
    std::vector<double> v(fields * n);
    for (std::size_t c = 0; c < fields; ++c) {
      const auto a = random_field(n, unsigned(10 + c));
      for (std::size_t p = 0; p < n; ++p) v[fields * p + c] = a[p];
      s.apply(a, alone[c]);
    }
    s.apply_interleaved(v, fields);
    for (std::size_t c = 0; c < fields; ++c)
      for (std::size_t p = 0; p < n; ++p) ASSERT_EQ(v[fields * p + c], alone[c][p]) << "field " << c << " particle " << p;
  }
  std::vector<double> five(5 * n, 0.0);
  EXPECT_THROW(s.apply_interleaved(five, 5), std::invalid_argument);
}

TEST(HaloSmoothing, NothingCrossesALayerInterface) {
  TwoLayers t;
  HaloSmoothing s(t.lat, 6.0);
  s.update(t.lat, t.omega);
  std::vector<double> bc(t.lat.particles()), out;
  for (std::size_t p = 0; p < bc.size(); ++p) bc[p] = t.lat.layer[p] == kBondCoat ? 1.0 : 0.0;
  s.apply(bc, out);
  for (std::size_t p = 0; p < bc.size(); ++p) ASSERT_EQ(out[p] == 0.0, bc[p] == 0.0) << "particle " << p;
  for (std::size_t p = 0; p < bc.size(); ++p) {
    if (bc[p] > 0) {
      ASSERT_NEAR(out[p], 1.0, 1e-12) << "particle " << p;
    }
  }
}

TEST(HaloSmoothing, FollowsAConvertedParticle) {
  TwoLayers t;
  HaloSmoothing s(t.lat, 4.0);
  s.update(t.lat, t.omega);
  // Move one top-coat particle into the bond coat's layer (as tgo_growth relabels): it must then
  // average with the bond coat only.
  std::size_t q = 0;
  while (t.lat.layer[q] != kTopCoat) ++q;
  t.lat.layer[q] = kBondCoat;
  s.update(t.lat, t.omega);
  std::vector<double> field(t.lat.particles()), out;
  for (std::size_t p = 0; p < field.size(); ++p) field[p] = t.lat.layer[p] == kBondCoat ? 2.0 : -3.0;
  s.apply(field, out);
  EXPECT_NEAR(out[q], 2.0, 1e-12);
}

}  // namespace
