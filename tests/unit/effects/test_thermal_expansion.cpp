// thermal_expansion against theory (issue 4): a free single-layer body heated uniformly expands by
// alpha dT with no stress; a bar clamped along x reaches sigma_xx = -E alpha dT (uniaxial, plane
// stress: free in y); a free bilayer strip bends as Timoshenko's bimetal formula predicts.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "effects_test_util.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/solver/boundary.hpp"

namespace {
using namespace tbc;

using validation::heat;
using validation::ThermalRun;

constexpr double kE = 100e9, kAlpha = 12e-6, kT1 = 1100, kRmu = 0.5;

TEST(ThermalExpansion, FreeBodyExpandsByAlphaDtWithoutStress) {
  const Packing pk = test::rectangle_packing(1e-5, 1e-5, 1000);
  const double ratio = test::micro_ratio(pk, kRmu);
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {kE * ratio, kRmu, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  MaterialSet mats;
  mats.add(test::constant_layer("BC", 1, kE, 0.3, kAlpha));
  const ThermalRun r = heat(lat, {{BcKind::kFixed, "nearest:5e-6,5e-6", {}, {}, {}, {}}}, mats, micro, kT1);
  const double eth = kAlpha * (kT1 - 25);
  const AverageStrain e = average_strain(lat, r.u);
  const double err = std::max(std::abs(e.xx - eth), std::abs(e.yy - eth)) / eth;
  // Issue 4: expansion alpha dT; a uniform scaling is exactly stress-free, so round-off only (1e-9).
  RecordProperty("free_expansion_rel_error", std::to_string(err));
  EXPECT_LT(err, 1e-9) << "free_expansion_rel_error " << err;
  EXPECT_NEAR(e.xy, 0.0, 1e-9 * eth);
  double smax = 0;
  for (std::size_t p = 0; p < lat.particles(); ++p)
    smax = std::max({smax, std::abs(r.stress.xx[p]), std::abs(r.stress.yy[p]), std::abs(r.stress.xy[p])});
  // Issue 4: stress below 1e-6 of E alpha dT.
  EXPECT_LT(smax, 1e-6 * kE * eth) << "max |sigma| " << smax;
}

TEST(ThermalExpansion, ClampedBarReachesMinusEAlphaDt) {
  // Cut edges: bulk density up to the clamped edges (flush walls leave a looser, softer strip
  // that takes part of the imposed shortening: 2.6 % less stress at 1000 discs).
  const Packing pk = test::rectangle_packing(1e-5, 1e-5, 1000, 7, -1, PackingEdges::kPeriodicCut);
  const double ratio = test::micro_ratio(pk, kRmu);
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {kE * ratio, kRmu, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  MaterialSet mats;
  mats.add(test::constant_layer("BC", 1, kE, 0.3, kAlpha));
  BoundaryCondition pin{BcKind::kPrescribed, "nearest:0,5e-6", {}, {}, 0.0, {}};
  const ThermalRun r = heat(lat, {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "right", {}, {}, {}, {}}, pin},
                            mats, micro, kT1);
  // Interior (3 mean radii in from every edge), as the calibration measures E.
  const auto ids = interior_particles(lat, 3 * lat.mean_radius);
  const AverageStress s = average_stress(lat, r.stress, ids);
  const double theory = -kE * kAlpha * (kT1 - 25);
  const double err = std::abs(s.xx - theory) / std::abs(theory);
  // Issue 4: the theoretical thermal stress within 2 % (uniaxial: x clamped, y free).
  RecordProperty("clamped_stress_rel_error", std::to_string(err));
  EXPECT_LT(err, 0.02) << "clamped_stress_rel_error " << err << " sxx " << s.xx << " theory " << theory;
  EXPECT_LT(std::abs(s.yy), 0.02 * std::abs(theory));  // free in y
}

TEST(ThermalExpansion, BilayerBendsAsTimoshenkoBimetal) {
  const double w = 4e-5, h = 4e-6, h1 = 2e-6;
  const Packing pk = test::rectangle_packing(w, h, 1500, 11, h1);
  const double ratio = test::micro_ratio(test::rectangle_packing(1e-5, 1e-5, 1000), kRmu);
  const double E1 = kE, E2 = kE, a1 = 10e-6, a2 = 20e-6, T1 = 125;
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {E1 * ratio, kRmu, 1.0}},
                                                       {kTopCoat, {E2 * ratio, kRmu, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  MaterialSet mats;
  mats.add(test::constant_layer("BC", 1, E1, 0.3, a1));
  mats.add(test::constant_layer("TC", 3, E2, 0.3, a2));
  const ThermalRun r = heat(lat, {{BcKind::kFixed, "nearest:2e-5,2e-6", {}, {}, {}, {}}}, mats, micro, T1);
  // Curvature from uy = c0 + c1 x + c2 x^2 + c3 y + c4 x y + c5 y^2 over the central half.
  std::vector<std::size_t> ids;
  for (std::size_t p = 0; p < lat.particles(); ++p)
    if (std::abs(lat.x0[p] - 0.5 * w) < 0.25 * w) ids.push_back(p);
  Eigen::MatrixXd A(ids.size(), 6);
  Eigen::VectorXd b(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const double x = (lat.x0[ids[k]] - 0.5 * w) / h, y = (lat.y0[ids[k]] - 0.5 * h) / h;
    A.row(Eigen::Index(k)) << 1, x, x * x, y, x * y, y * y;
    b(Eigen::Index(k)) = r.u[3 * ids[k] + 1];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  const double kappa = -2 * c(2) / (h * h);  // TC (top) expands more: the ends bend down
  const double m = h1 / (h - h1), n = E1 / E2, dT = T1 - 25;
  const double theory = 6 * (a2 - a1) * dT * (1 + m) * (1 + m) /
                        (h * (3 * (1 + m) * (1 + m) + (1 + m * n) * (m * m + 1 / (m * n))));
  const double err = std::abs(kappa - theory) / theory;
  // Issue 4: Timoshenko's bimetal curvature within 3 %.
  RecordProperty("bimetal_rel_error", std::to_string(err));
  EXPECT_LT(err, 0.03) << "bimetal_rel_error " << err << " kappa " << kappa << " theory " << theory;
}

}  // namespace
