// Tests of the explicit solver: dynamic relaxation reaches the implicit solution (1e-4 relative L2,
// issue 3) with the linear and the co-rotational kernel, the critical step is stable, and plain
// undamped dynamics keeps the total energy bounded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tbc/packing/pack.hpp"
#include "tbc/solver/explicit.hpp"
#include "tbc/solver/implicit.hpp"

namespace {

double rel_l2(const std::vector<double>& a, const std::vector<double>& b, const tbc::Lattice& lat) {
  // translations only (m); the rotations are compared through their effect on the translations
  double num = 0, den = 0;
  for (std::size_t p = 0; p < lat.particles(); ++p)
    for (int c = 0; c < 2; ++c) {
      num += (a[3 * p + c] - b[3 * p + c]) * (a[3 * p + c] - b[3 * p + c]);
      den += b[3 * p + c] * b[3 * p + c];
    }
  return std::sqrt(num / den);
}

struct Problem {
  tbc::Lattice lat;
  std::vector<tbc::BoundaryCondition> bcs;
  std::vector<double> f;
};

Problem make_problem() {
  tbc::PackOptions opt;
  opt.rcp.particles = 200;
  opt.rcp.seed = 7;
  const tbc::Packing pk = tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 1e-5), opt);
  Problem pr{tbc::build_lattice(pk, {{tbc::kBondCoat, {100e9, 0.5, 5000.0}}}), {}, {}};
  pr.bcs = {{tbc::BcKind::kSymmetry, "left", {}, {}, {}, {}}, {tbc::BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  // traction 1 MPa in x on the right and a shear 0.3 MPa on the top: strain ~1e-5
  pr.f = tbc::external_forces(pr.lat, {{"right", 1e6, 0.0, true}, {"top", 0.3e6, 0.0, true}});
  return pr;
}

TEST(Explicit, RelaxationAgreesWithImplicit) {
  const Problem pr = make_problem();
  tbc::ImplicitSolver imp(pr.lat, tbc::make_dof_map(pr.lat, pr.bcs));
  const auto u_imp = imp.solve(pr.f);
  for (auto kin : {tbc::Kinematics::kCorotational, tbc::Kinematics::kLinear}) {
    tbc::ExplicitOptions o;
    o.kinematics = kin;
    // Relative residual: 1e-8 for the linear kernel; the co-rotational relaxation slows down below
    // ~2e-7 (a slow mode the adaptive damping estimates poorly), so 1e-6 there. Both must still
    // give displacements within the 1e-4.
    o.tolerance = kin == tbc::Kinematics::kLinear ? 1e-8 : 1e-6;
    o.max_steps = 400000;
    tbc::ExplicitSolver ex(pr.lat, tbc::make_dof_map(pr.lat, pr.bcs), o);
    const auto res = ex.relax(pr.f, 1.0, [](std::int64_t n, double r) { if (std::getenv("TBC_TEST_VERBOSE")) std::printf("  step %lld residual %.3g\n", (long long)n, r); });
    ASSERT_TRUE(res.converged) << res.steps << " steps, residual " << res.residual;
    const double d = rel_l2(ex.displacement(), u_imp, pr.lat);
    // Issue 3: displacements within 1e-4 relative (L2). The co-rotational kernel differs from the
    // linear one by O(strain) ~ 1e-5 here, inside the same bound.
    std::printf("explicit (%s) vs implicit: rel L2 %.3g after %lld steps\n",
                kin == tbc::Kinematics::kLinear ? "linear" : "corotational", d, (long long)res.steps);
    EXPECT_LT(d, 1e-4) << (kin == tbc::Kinematics::kLinear ? "linear" : "corotational") << " after "
                       << res.steps << " steps";
  }
}

TEST(Explicit, UndampedEnergyStaysBounded) {
  const Problem pr = make_problem();
  tbc::ExplicitOptions o;
  o.damping = false;
  tbc::ExplicitSolver ex(pr.lat, tbc::make_dof_map(pr.lat, pr.bcs), o);
  // Sudden load: E_total(0) = 0; the maximum elastic energy is of order the static work W.
  tbc::ImplicitSolver imp(pr.lat, tbc::make_dof_map(pr.lat, pr.bcs));
  const auto u_static = imp.solve(pr.f);
  double work = 0;
  for (std::size_t d = 0; d < u_static.size(); ++d) work += pr.f[d] * u_static[d];
  double emax = 0;
  for (int k = 0; k < 20; ++k) {
    ex.step(pr.f, 1.0, 200);
    emax = std::max(emax, std::abs(ex.total_energy(pr.f)));
  }
  // Velocity Verlet conserves a shadow energy: drift below 1 % of the work over 4000 steps at
  // 0.8 of the critical step (an unstable step grows it by orders of magnitude).
  EXPECT_LT(emax, 0.01 * work);
  EXPECT_GT(ex.time_step(), 0.0);
}

}  // namespace

#ifdef _OPENMP
#include <omp.h>
#endif
#include <cstring>

namespace {
// The explicit solver on a lattice large enough for the parallel loops (15,000 discs, 45,000
// unknowns, 34,000 bonds): dynamic relaxation and plain steps give the same bits with 1, 2 and 3 threads.
TEST(Explicit, SameBitsForAnyThreadCount) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#else
  tbc::PackOptions opt;
  opt.rcp.particles = 15000;
  opt.rcp.seed = 3;
  const double side = 1e-5 * std::sqrt(15.0);
  const tbc::Packing pk = tbc::make_packing(*tbc::make_rectangle_domain(side, side), opt);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {100e9, 0.5, 5000.0}}});
  const std::vector<tbc::BoundaryCondition> bcs = {{tbc::BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                                   {tbc::BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  const auto f = tbc::external_forces(lat, {{"right", 1e6, 0.0, true}, {"top", 0.3e6, 0.0, true}});
  const int before = omp_get_max_threads();
  std::vector<double> u_relax[3], u_step[3];
  double residual[3];
  for (int t = 1; t <= 3; ++t) {
    omp_set_num_threads(t);
    tbc::ExplicitOptions o;
    o.max_steps = 100;
    o.tolerance = 0;
    tbc::ExplicitSolver ex(lat, tbc::make_dof_map(lat, bcs), o);
    ASSERT_GE(ex.displacement().size(), 32768u);
    ASSERT_GE(lat.bonds.size(), 32768u);
    residual[t - 1] = ex.relax(f).residual;
    u_relax[t - 1] = ex.displacement();
    ex.step(f, 1.0, 20);
    u_step[t - 1] = ex.displacement();
  }
  omp_set_num_threads(before);
  double umax = 0;
  for (double v : u_step[0]) umax = std::max(umax, std::abs(v));
  EXPECT_GT(umax, 0.0);
  for (int t = 2; t <= 3; ++t) {
    EXPECT_EQ(std::memcmp(u_relax[0].data(), u_relax[t - 1].data(), u_relax[0].size() * sizeof(double)), 0) << t;
    EXPECT_EQ(std::memcmp(u_step[0].data(), u_step[t - 1].data(), u_step[0].size() * sizeof(double)), 0) << t;
    EXPECT_EQ(residual[0], residual[t - 1]) << t;
  }
#endif
}
}  // namespace

namespace {
// step() is kick-drift-kick velocity Verlet, written here with the public pieces (expand,
// internal_forces, restrict_to): the fused loops give the same bits.
TEST(Explicit, StepIsPlainVelocityVerlet) {
  const Problem pr = make_problem();
  const tbc::DofMap map = tbc::make_dof_map(pr.lat, pr.bcs);
  tbc::ExplicitOptions o;
  o.damping = false;
  tbc::ExplicitSolver ex(pr.lat, map, o);
  constexpr int kSteps = 40;
  ex.step(pr.f, 1.0, kSteps);
  const std::size_t nr = std::size_t(map.reduced);
  std::vector<double> inv_m(nr, 0.0), m(nr, 0.0);
  for (std::size_t d = 0; d < 3 * pr.lat.particles(); ++d)
    if (map.index[d] >= 0) m[std::size_t(map.index[d])] += d % 3 == 2 ? pr.lat.inertia[d / 3] : pr.lat.mass[d / 3];
  for (std::size_t k = 0; k < nr; ++k) inv_m[k] = 1.0 / m[k];
  const double dt = ex.time_step();
  std::vector<double> ur(nr, 0.0), v(nr, 0.0), u, fint, r_full(pr.f.size()), r;
  auto accel = [&] {
    tbc::expand(map, ur, 1.0, u);
    tbc::internal_forces(pr.lat, u, o.kinematics, fint);
    for (std::size_t d = 0; d < r_full.size(); ++d) r_full[d] = fint[d] + pr.f[d];
    tbc::restrict_to(map, r_full, r);
  };
  accel();
  for (int n = 0; n < kSteps; ++n) {
    for (std::size_t k = 0; k < nr; ++k) v[k] += 0.5 * dt * r[k] * inv_m[k], ur[k] += dt * v[k];
    accel();
    for (std::size_t k = 0; k < nr; ++k) v[k] += 0.5 * dt * r[k] * inv_m[k];
  }
  double umax = 0;
  for (double x : u) umax = std::max(umax, std::abs(x));
  EXPECT_GT(umax, 0.0);
  ASSERT_EQ(u.size(), ex.displacement().size());
  EXPECT_EQ(std::memcmp(u.data(), ex.displacement().data(), u.size() * sizeof(double)), 0);
  // Four calls of 10 steps continue one trajectory (the forces of a call's last state open the
  // next call): the same bits as one call of 40.
  tbc::ExplicitSolver split(pr.lat, map, o);
  for (int c = 0; c < 4; ++c) split.step(pr.f, 1.0, kSteps / 4);
  EXPECT_EQ(std::memcmp(u.data(), split.displacement().data(), u.size() * sizeof(double)), 0);
}
}  // namespace
