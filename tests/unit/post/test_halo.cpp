// The halo (mesoscale) stress under uniform tension: a 2000-disc packing of one material, left
// edge symmetric, 10 MPa traction on the right; the Zhou stress fluctuates from disc to disc and
// the halo average over R = 3 mean radii must lower its coefficient of variation. Plus the halo
// of a constant field is that constant (1e-12) and of a linear field is exact at the centre of a
// symmetric neighbourhood.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tbc/lattice/stress.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/post/halo.hpp"
#include "tbc/solver/implicit.hpp"

namespace {
using namespace tbc::post;

TEST(PostHalo, SmoothingReducesCoefficientOfVariationUnderUniformTension) {
  tbc::PackOptions opt;
  opt.rcp.particles = 2000;
  opt.rcp.seed = 7;
  const tbc::Packing pk = tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 1e-5), opt);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {100e9, 0.5, 1.0}}});
  std::vector<tbc::BoundaryCondition> bcs = {{tbc::BcKind::kSymmetry, "left", 'x', {}, {}, {}},
                                             {tbc::BcKind::kPrescribed, "nearest:0,5e-6", {}, {}, 0.0, {}}};
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, bcs));
  const double traction = 10e6;
  const auto u = solver.solve(tbc::external_forces(lat, {tbc::Load{"right", traction, 0.0, true}}));
  std::vector<double> fint;
  std::vector<tbc::BondForces> bf;
  tbc::internal_forces(lat, u, tbc::Kinematics::kLinear, fint, &bf);
  const tbc::ParticleStress s = tbc::zhou_stress(lat, u, bf);
  const double R = 3 * lat.mean_radius;
  HaloOptions ho;
  ho.radius = R;
  const HaloStress h = halo_stress(lat.x0, lat.y0, lat.radius, lat.layer, s.xx, s.yy, s.xy, ho);
  // Interior: whole halos, away from the loaded and free edges (R + 3 mean radii).
  std::vector<char> in(lat.particles());
  const double m = R + 3 * lat.mean_radius;
  for (std::size_t i = 0; i < lat.particles(); ++i)
    in[i] = lat.x0[i] > m && lat.x0[i] < 1e-5 - m && lat.y0[i] > m && lat.y0[i] < 1e-5 - m;
  const double raw = coefficient_of_variation(s.xx, in), smooth = coefficient_of_variation(h.xx, in);
  std::printf("uniform tension 10 MPa, 2000 discs, R = 3 mean radii: CoV(sxx) raw %.4f, halo %.4f\n", raw, smooth);
  EXPECT_GT(raw, 0.05);             // the raw Zhou stress does fluctuate
  EXPECT_LT(smooth, 0.6 * raw);     // the halo removes at least 40 % of it
  // The mean is kept: the area-weighted raw mean and the plain mean of the halo stress over the
  // interior both within 3 % of the traction (the interior carries 1-2 % more, test_implicit.cpp).
  double a = 0, wa = 0, b = 0, nb = 0;
  for (std::size_t i = 0; i < lat.particles(); ++i)
    if (in[i]) a += lat.radius[i] * lat.radius[i] * s.xx[i], wa += lat.radius[i] * lat.radius[i], b += h.xx[i], nb += 1;
  EXPECT_NEAR(a / wa, traction, 0.03 * traction);
  EXPECT_NEAR(b / nb, traction, 0.03 * traction);
}

TEST(PostHalo, ConstantAndLinearFields) {
  // 11 x 11 grid, spacing 1: a constant stays constant; the centre of a linear field is exact
  // (its neighbourhood is symmetric); the count at the centre with R = 1.5 is 9 (3 x 3).
  std::vector<double> x, y, r, c, lin;
  std::vector<std::uint8_t> l;
  for (int j = 0; j < 11; ++j)
    for (int i = 0; i < 11; ++i) x.push_back(i), y.push_back(j), r.push_back(0.5), l.push_back(1), c.push_back(3.0), lin.push_back(2.0 * i + j);
  HaloOptions ho;
  ho.radius = 1.5;
  const HaloStress h = halo_stress(x, y, r, l, c, lin, c, ho);
  for (double v : h.xx) ASSERT_NEAR(v, 3.0, 1e-12);
  EXPECT_NEAR(h.yy[60], lin[60], 1e-12);
  EXPECT_EQ(h.count[60], 9);
  EXPECT_EQ(h.count[0], 4);  // a corner: itself and 3 neighbours
  // Layers are kept apart: a different label in the neighbourhood is left out.
  l[61] = 2;
  EXPECT_EQ(halo_stress(x, y, r, l, c, lin, c, ho).count[60], 8);
}

}  // namespace
