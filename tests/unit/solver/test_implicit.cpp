// Tests of the implicit solver and boundary conditions against theory: a cantilever of a straight
// beam chain (Euler-Bernoulli tip deflection and rotation), uniform tension of a packing (interior
// Zhou stress = applied traction), rigid motion gives zero stress, free rigid-body modes are a
// clear InputError naming the motion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tbc/core/errors.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/solver/calibration.hpp"
#include "tbc/solver/implicit.hpp"

namespace {

// A straight chain of n equal discs of radius r along x, bonded neighbour to neighbour.
tbc::Packing chain(int n, double r) {
  tbc::Packing p;
  for (int k = 0; k < n; ++k) {
    p.x.push_back(2 * r * k);
    p.y.push_back(0.0);
    p.radius.push_back(r);
    p.layer.push_back(tbc::kBondCoat);
  }
  for (int k = 0; k + 1 < n; ++k) {
    p.bond_i.push_back(k);
    p.bond_j.push_back(k + 1);
    p.bond_interface.push_back(0);
  }
  p.boundary["left"] = {0};
  p.boundary["right"] = {n - 1};
  p.boundary["bottom"] = {};
  p.boundary["top"] = {};
  p.domain.x_min = -r;
  p.domain.x_max = 2 * r * (n - 1) + r;
  p.domain.y_min = -r;
  p.domain.y_max = r;
  p.quality.packing_fraction = 0.85;
  return p;
}

TEST(Implicit, CantileverMatchesBeamTheory) {
  const int n = 21;
  const double r = 1e-6, E = 200e9, r_mu = 0.5, F = 1e-3;
  const tbc::Lattice lat = tbc::build_lattice(chain(n, r), {{tbc::kBondCoat, {E, r_mu, 1.0}}});
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, {{tbc::BcKind::kFixed, "left", {}, {}, {}, {}}}));
  const auto u = solver.solve(tbc::external_forces(lat, {{"right", 0.0, -F, false}}));
  const double L = 2 * r * (n - 1), EI = lat.bonds[0].section.E * lat.bonds[0].section.I;
  // Euler-Bernoulli elements are exact at the nodes for end loads: 1e-9 relative (round-off).
  EXPECT_NEAR(u[3 * (n - 1) + 1], -F * L * L * L / (3 * EI), 1e-9 * F * L * L * L / (3 * EI));
  EXPECT_NEAR(u[3 * (n - 1) + 2], -F * L * L / (2 * EI), 1e-9 * F * L * L / (2 * EI));
  // Axial load: tip elongation F L / (E A).
  const auto ua = solver.solve(tbc::external_forces(lat, {{"right", F, 0.0, false}}));
  const double EA = lat.bonds[0].section.E * lat.bonds[0].section.A;
  EXPECT_NEAR(ua[3 * (n - 1)], F * L / EA, 1e-9 * F * L / EA);
}

TEST(Implicit, TwoLayerBarIsSeriesStiffness) {
  // Chain of 21 discs: 0..10 BC (E1), 11..20 TGO (E2); bond 10-11 crosses the interface and is
  // two half-beams in series. Tip elongation F 2r / A (10.5 / E1 + 9.5 / E2), exact for the
  // linear lattice: 1e-9 relative.
  tbc::Packing pk = chain(21, 1e-6);
  for (int k = 11; k < 21; ++k) pk.layer[k] = tbc::kOxide;
  pk.bond_interface[10] = 1;
  const double E1 = 183e9, E2 = 380e9, r_mu = 0.5, F = 1e-3;
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {E1, r_mu, 1.0}}, {tbc::kOxide, {E2, r_mu, 1.0}}});
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, {{tbc::BcKind::kFixed, "left", {}, {}, {}, {}}}));
  const auto u = solver.solve(tbc::external_forces(lat, {{"right", F, 0.0, false}}));
  const double A = lat.bonds[0].section.A, expected = F * 2e-6 / A * (10.5 / E1 + 9.5 / E2);
  EXPECT_NEAR(u[3 * 20], expected, 1e-9 * expected);
}

tbc::Packing square_packing(int particles, std::uint64_t seed) {
  tbc::PackOptions opt;
  opt.rcp.particles = particles;
  opt.rcp.seed = seed;
  return tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 1e-5), opt);
}

TEST(Implicit, UniformTensionInteriorStressEqualsTraction) {
  // Cut edges: the packing is the bulk medium up to the edges and phi holds up to them, so the
  // Omega-weighted Zhou stress of a full-height strip (3 mean radii in from the loaded edges) is
  // the virial of the strip: free top/bottom, so it must equal the traction. (The interior alone
  // carries 1-2 % more because the free edge bands, with fewer bonds, carry less.)
  const tbc::Packing pk = square_packing(2000, 3);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {100e9, 0.5, 1.0}}});
  const tbc::TensileResult t = tbc::tensile_test(lat, 2e6);
  // Issue 3: average stress = applied traction within 1 %.
  EXPECT_NEAR(t.strip_sxx, t.traction, 0.01 * t.traction);
  EXPECT_GT(t.E, 0.0);
  EXPECT_GT(t.nu, 0.0);
}

// A centred side load (Load::centred): the shares sum to the total force and have no first moment
// about the side's midpoint, so the resultant acts there; equal shares put it at the mean position
// of the side's particles, which a random packing leaves off the midpoint.
TEST(Implicit, CentredSideLoadActsAtTheMidpoint) {
  const tbc::Packing pk = square_packing(800, 4);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {100e9, 0.5, 1.0}}});
  const double ymid = 0.5 * (lat.y_min + lat.y_max), F = 2.0;
  auto moment = [&](const std::vector<double>& f, double& total) {
    double m = 0;
    total = 0;
    for (std::size_t p = 0; p < lat.particles(); ++p) total += f[3 * p], m += f[3 * p] * (lat.y0[p] - ymid);
    return m;
  };
  double total = 0;
  const double m_centred = moment(tbc::external_forces(lat, {{"right", F, 0.0, false, true}}), total);
  EXPECT_NEAR(total, F, 1e-12 * F);
  EXPECT_LT(std::abs(m_centred), 1e-12 * F * (lat.y_max - lat.y_min));
  const double m_equal = moment(tbc::external_forces(lat, {{"right", F, 0.0, false}}), total);
  EXPECT_NEAR(total, F, 1e-12 * F);
  EXPECT_GT(std::abs(m_equal), 1e3 * std::abs(m_centred));  // the packing's offset, which centring removes
  EXPECT_THROW(tbc::external_forces(lat, {{"nearest:0,0", F, 0.0, false, true}}), tbc::InputError);  // not a side
}

TEST(Implicit, RigidMotionGivesZeroStress) {
  const tbc::Packing pk = square_packing(500, 4);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {100e9, 0.5, 1.0}}});
  const double phi = std::numbers::pi / 6, c = std::cos(phi), s = std::sin(phi);
  std::vector<double> u_small(lat.dofs()), u_big(lat.dofs()), f;
  const double w = 1e-6;
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    u_small[3 * p] = 1e-9 - w * lat.y0[p];
    u_small[3 * p + 1] = 2e-9 + w * lat.x0[p];
    u_small[3 * p + 2] = w;
    u_big[3 * p] = c * lat.x0[p] - s * lat.y0[p] - lat.x0[p] + 1e-7;
    u_big[3 * p + 1] = s * lat.x0[p] + c * lat.y0[p] - lat.y0[p];
    u_big[3 * p + 2] = phi;
  }
  // Scale: the stress of a strain of 1e-6 (the size of the small rotation), E_M ~ 1e10 Pa.
  std::vector<tbc::BondForces> bf;
  tbc::internal_forces(lat, u_small, tbc::Kinematics::kLinear, f, &bf);
  auto st = tbc::zhou_stress(lat, u_small, bf);
  for (std::size_t p = 0; p < lat.particles(); ++p)
    ASSERT_LT(tbc::von_mises(st.xx[p], st.yy[p], st.xy[p]), 1e-9 * 1e10 * w) << p;
  // Co-rotational, 30 degrees: zero to round-off (1e-9 of E_mu * the rotation).
  tbc::internal_forces(lat, u_big, tbc::Kinematics::kCorotational, f, &bf);
  st = tbc::zhou_stress(lat, u_big, bf);
  for (std::size_t p = 0; p < lat.particles(); ++p)
    ASSERT_LT(tbc::von_mises(st.xx[p], st.yy[p], st.xy[p]), 1e-9 * 100e9 * phi) << p;
}

TEST(Implicit, FreeRigidModeIsAnInputError) {
  const tbc::Packing pk = square_packing(500, 5);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {100e9, 0.5, 1.0}}});
  auto message = [&](const std::vector<tbc::BoundaryCondition>& bcs) {
    try {
      tbc::ImplicitSolver s(lat, tbc::make_dof_map(lat, bcs));
    } catch (const tbc::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{tbc::BcKind::kSymmetry, "left", {}, {}, {}, {}}}).find("translation in y"), std::string::npos);
  EXPECT_NE(message({{tbc::BcKind::kSymmetry, "bottom", {}, {}, {}, {}}}).find("translation in x"), std::string::npos);
  EXPECT_NE(message({{tbc::BcKind::kCoupled, "right", {}, {}, {}, {}},
                     {tbc::BcKind::kSymmetry, "bottom", {}, {}, {}, {}}})
                .find("translation in x"),
            std::string::npos);
  EXPECT_NE(message({{tbc::BcKind::kPrescribed, "nearest:0,0", {}, 0.0, 0.0, {}}}).find("rotation"), std::string::npos);
  EXPECT_EQ(message({{tbc::BcKind::kSymmetry, "left", {}, {}, {}, {}}, {tbc::BcKind::kSymmetry, "bottom", {}, {}, {}, {}}}),
            "no error");
  EXPECT_THROW(tbc::make_dof_map(lat, {{tbc::BcKind::kFixed, "middle", {}, {}, {}, {}}}), tbc::InputError);
}

}  // namespace

namespace {

// Geometrically nonlinear implicit route (Newton on the co-rotational lattice).
TEST(ImplicitCorotational, EndMomentBendsAChainIntoAQuarterCircle) {
  // Elastica of a cantilever under an end moment M: a circular arc of curvature M / EI; with
  // M L / EI = pi / 2 the tip sits at (2L/pi, 2L/pi) and has turned by pi/2. Co-rotational
  // Euler-Bernoulli elements under a constant moment put their nodes on that arc (chords), so the
  // tip agrees to the Newton tolerance; 0.1 % stated. Ten load increments.
  const int n = 41;
  const double r = 1e-6;
  const tbc::Lattice lat = tbc::build_lattice(chain(n, r), {{tbc::kBondCoat, {200e9, 0.5, 1.0}}});
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, {{tbc::BcKind::kFixed, "left", {}, {}, {}, {}}}));
  const double L = 2 * r * (n - 1), EI = lat.bonds[0].section.E * lat.bonds[0].section.I;
  const double M = M_PI / 2 * EI / L;
  std::vector<double> u;
  int total = 0;
  for (int step = 1; step <= 10; ++step) {
    std::vector<double> f(lat.dofs(), 0.0);
    f[3 * (n - 1) + 2] = M * step / 10.0;
    int it = 0;
    u = solver.solve_corotational(f, 1.0, u, 1e-10, 30, &it);
    total += it;
  }
  const double xt = lat.x0[n - 1] + u[3 * (n - 1)], yt = u[3 * (n - 1) + 1];
  std::printf("quarter circle: tip (%.6g, %.6g) L, theory (%.6g, %.6g) L, rotation %.6g rad; %d Newton iterations\n",
              xt / L, yt / L, 2 / M_PI, 2 / M_PI, u[3 * (n - 1) + 2], total);
  EXPECT_NEAR(xt, 2 * L / M_PI, 1e-3 * L);
  EXPECT_NEAR(yt, 2 * L / M_PI, 1e-3 * L);
  EXPECT_NEAR(u[3 * (n - 1) + 2], M_PI / 2, 1e-3);
  EXPECT_LT(total, 100);  // Newton: a few iterations per increment
}

TEST(ImplicitCorotational, SmallLoadMatchesTheLinearSolution) {
  const tbc::Packing pk = square_packing(400, 5);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {200e9, 0.5, 1.0}}});
  const std::vector<tbc::BoundaryCondition> bcs = {{tbc::BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                                   {tbc::BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, bcs));
  const auto f = tbc::external_forces(lat, {{"right", 1e5, 0.0, true}, {"top", 0.5e5, 0.0, true}});  // strain ~1e-6
  const auto ul = solver.solve(f);
  const auto un = solver.solve_corotational(f, 1.0, {}, 1e-9);
  double d2 = 0, n2 = 0;
  for (std::size_t k = 0; k < ul.size(); ++k) d2 += (un[k] - ul[k]) * (un[k] - ul[k]), n2 += ul[k] * ul[k];
  // Geometric nonlinearity is of the order of the strain and the rotations (1e-6): 1e-5 relative.
  EXPECT_LT(std::sqrt(d2 / n2), 1e-5);
}

TEST(ImplicitCorotational, FiniteRigidRotationCreatesNoStress) {
  // One end of a packing's left edge turned by 30 degrees, nothing else held: the equilibrium is
  // the rigid rotation of the whole body about that particle, with zero stress.
  const tbc::Packing pk = square_packing(300, 6);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {200e9, 0.5, 1.0}}});
  const std::string pivot = "nearest:0,0";
  const auto ids = tbc::resolve_set(lat, pivot);
  const double a = M_PI / 6;
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, {{tbc::BcKind::kPrescribed, pivot, {}, 0.0, 0.0, a}}));
  std::vector<double> u;
  for (int step = 1; step <= 6; ++step)
    u = solver.solve_corotational(std::vector<double>(lat.dofs(), 0.0), step / 6.0, u, 1e-11, 30);
  const std::size_t p0 = std::size_t(ids[0]);
  double worst = 0;
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    const double X = lat.x0[p] - lat.x0[p0], Y = lat.y0[p] - lat.y0[p0];
    const double ux = std::cos(a) * X - std::sin(a) * Y - X, uy = std::sin(a) * X + std::cos(a) * Y - Y;
    worst = std::max({worst, std::abs(u[3 * p] - ux), std::abs(u[3 * p + 1] - uy), std::abs(u[3 * p + 2] - a) * lat.mean_radius});
  }
  std::vector<tbc::BondForces> bf;
  std::vector<double> f;
  tbc::internal_forces(lat, u, tbc::Kinematics::kCorotational, f, &bf);
  double fmax = 0;
  for (const auto& e : bf) for (double v : e) fmax = std::max(fmax, std::abs(v));
  // Displacements are of the size of the body (5e-6 m): 1e-9 of it; bond forces against a force
  // scale E A of a bond times 1e-9.
  EXPECT_LT(worst, 1e-9 * 1e-5);
  EXPECT_LT(fmax, 1e-9 * lat.bonds[0].section.E * lat.bonds[0].section.A);
}

}  // namespace
