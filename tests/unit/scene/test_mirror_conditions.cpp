// Mirror conditions against an independent reference: the same packing doubled explicitly (the
// discs plus their images, bonded by the same rule) and solved whole. A symmetric problem on the
// doubled lattice must give, on the original half, exactly what the half lattice with mirror-image
// bonds gives (displacements and Zhou stresses to round-off). And the reason they exist: a free
// body under a uniform eigenstrain (uniform heating) with mirror conditions stays stress-free,
// where normal-displacement conditions on the scattered edge discs of a cut packing do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tbc/core/errors.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/packing/bond_network.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/scene/mirror_conditions.hpp"
#include "tbc/solver/explicit.hpp"
#include "tbc/solver/implicit.hpp"

namespace {

using tbc::BcKind;
const std::map<std::uint8_t, tbc::MicroMaterial> kMaterial = {{tbc::kBondCoat, {1e11, 0.5, 1000.0}}};
constexpr double kW = 6e-6, kH = 6e-6;

tbc::Packing cut_packing(int particles, std::uint64_t seed) {
  tbc::PackOptions opt;
  opt.rcp.particles = particles;
  opt.rcp.seed = seed;
  opt.rcp.edges = tbc::PackingEdges::kPeriodicCut;
  return tbc::make_packing(*tbc::make_rectangle_domain(kW, kH), opt);
}

/// The packing and its mirror image across the line x = coord, as one packing: disc k and its image
/// n + k; bonds: the packing's, their images, and for each mirror pair (i, j) the bonds i - image(j)
/// and j - image(i) (once for i == j). Sets: bottom and top over both halves; the images of left
/// and right as sets "left_image" and "right_image".
tbc::Packing doubled(const tbc::Packing& p, double coord) {
  const auto n = std::int32_t(p.particles());
  tbc::Packing d = p;
  for (std::int32_t k = 0; k < n; ++k) {
    d.x.push_back(2 * coord - p.x[k]);
    d.y.push_back(p.y[k]);
    d.radius.push_back(p.radius[k]);
    d.layer.push_back(p.layer[k]);
  }
  for (std::size_t b = 0; b < p.bonds(); ++b) {
    d.bond_i.push_back(p.bond_i[b] + n);
    d.bond_j.push_back(p.bond_j[b] + n);
  }
  for (const auto& [i, j] : tbc::mirror_bond_pairs(p.x, p.y, p.radius, 0, coord, p.generator.gap_tolerance)) {
    d.bond_i.push_back(i);
    d.bond_j.push_back(j + n);
    if (i != j) {
      d.bond_i.push_back(j);
      d.bond_j.push_back(i + n);
    }
  }
  d.bond_interface.assign(d.bond_i.size(), 0);
  for (const std::string name : {"left", "right"})  // the images of an edge set: a set of their own
    for (auto id : p.boundary.at(name)) d.boundary[name + "_image"].push_back(id + n);
  for (const std::string name : {"bottom", "top"})  // bottom and top run across both halves
    for (auto id : p.boundary.at(name)) d.boundary[name].push_back(id + n);
  d.domain.x_min = std::min(p.domain.x_min, 2 * coord - p.domain.x_max);
  d.domain.x_max = std::max(p.domain.x_max, 2 * coord - p.domain.x_min);
  return d;
}

/// A mechanical eigenstrain that is symmetric about any vertical line: bonds whose midpoint lies in
/// the upper half lengthen by 0.2 %.
void lengthen_upper_bonds(tbc::Lattice& lat) {
  for (auto& b : lat.bonds)
    if (lat.y0[b.i] + lat.y0[b.j] > kH) b.rest_length *= 1.002;
}

struct Solution {
  std::vector<double> u;
  tbc::ParticleStress s;
};

Solution solve(const tbc::Lattice& lat, const std::vector<tbc::BoundaryCondition>& bcs, double ty) {
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, bcs));
  Solution r;
  r.u = solver.solve(tbc::external_forces(lat, {{"top", 0.0, ty, true}}));
  std::vector<tbc::BondForces> bf;
  std::vector<double> f;
  tbc::internal_forces(lat, r.u, tbc::Kinematics::kLinear, f, &bf);
  r.s = tbc::zhou_stress(lat, r.u, bf);
  return r;
}

/// Largest difference of the half's particle fields from the doubled lattice's first n particles,
/// relative to the largest value: {displacement, stress}.
std::pair<double, double> difference(const Solution& half, const Solution& whole, std::size_t n) {
  double du = 0, umax = 0, ds = 0, smax = 0;
  for (std::size_t k = 0; k < 3 * n; ++k) {
    if (k % 3 == 2) continue;
    du = std::max(du, std::abs(half.u[k] - whole.u[k]));
    umax = std::max(umax, std::abs(whole.u[k]));
  }
  for (std::size_t p = 0; p < n; ++p) {
    ds = std::max({ds, std::abs(half.s.xx[p] - whole.s.xx[p]), std::abs(half.s.yy[p] - whole.s.yy[p]),
                   std::abs(half.s.xy[p] - whole.s.xy[p])});
    smax = std::max({smax, std::abs(whole.s.xx[p]), std::abs(whole.s.yy[p])});
  }
  return {du / umax, ds / smax};
}

TEST(MirrorConditions, FixedLineEqualsTheDoubledLattice) {
  const tbc::Packing pk = cut_packing(600, 5);
  const std::vector<tbc::BoundaryCondition> half_bcs = {{BcKind::kMirror, "left", {}, {}, {}, {}},
                                                        {BcKind::kFixed, "bottom", {}, {}, {}, {}}};
  tbc::Lattice half = tbc::build_lattice(pk, kMaterial);
  ASSERT_GT(tbc::add_mirror_conditions(half, pk, half_bcs, kMaterial), 10u);
  lengthen_upper_bonds(half);
  tbc::Lattice whole = tbc::build_lattice(doubled(pk, pk.domain.x_min), kMaterial);
  lengthen_upper_bonds(whole);
  const Solution a = solve(half, half_bcs, 2e7);
  const Solution b = solve(whole, {{BcKind::kFixed, "bottom", {}, {}, {}, {}}}, 2e7);
  const auto [du, ds] = difference(a, b, pk.particles());
  // The same linear system up to the order of summation: round-off only.
  EXPECT_LT(du, 1e-9);
  EXPECT_LT(ds, 1e-9);
}

TEST(MirrorConditions, MovingLineEqualsTheDoubledLattice) {
  const tbc::Packing pk = cut_packing(600, 6);
  const std::vector<tbc::BoundaryCondition> half_bcs = {{BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                                        {BcKind::kMirrorCoupled, "right", {}, {}, {}, {}},
                                                        {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  tbc::Lattice half = tbc::build_lattice(pk, kMaterial);
  tbc::add_mirror_conditions(half, pk, half_bcs, kMaterial);
  ASSERT_EQ(half.extra_dofs, 1u);
  lengthen_upper_bonds(half);
  tbc::Lattice whole = tbc::build_lattice(doubled(pk, pk.domain.x_max), kMaterial);
  lengthen_upper_bonds(whole);
  // The moving line is the mirror plane of a doubled cell whose far edge (the image of the left
  // edge, held at ux = 0) moves as one: free, so with no net force, as the line in the half.
  const Solution a = solve(half, half_bcs, -1e7);
  const Solution b = solve(whole, {{BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                   {BcKind::kCoupled, "left_image", 'x', {}, {}, {}},
                                   {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}}, -1e7);
  const auto [du, ds] = difference(a, b, pk.particles());
  // Round-off again, but larger: in the doubled lattice a disc near the line and its image are two
  // discs joined by a very short beam (the 12 EI / L^3 shear stiffness of a bond of a few percent
  // of a radius), which raises the condition number by orders of magnitude; the half lattice has
  // them as one disc, where that term cancels.
  EXPECT_LT(du, 1e-7);
  EXPECT_LT(ds, 1e-7);
}

// A moving line held at a prescribed normal displacement (a frictionless grip, as the relaxation
// bar of the creep validation is held): the free line's solution, with its displacement then
// prescribed, is the same solution; the line DOF leaves the unknowns.
TEST(MirrorConditions, PrescribedMovingLineHoldsItsValue) {
  const tbc::Packing pk = cut_packing(600, 6);
  std::vector<tbc::BoundaryCondition> bcs = {{BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                             {BcKind::kMirrorCoupled, "right", {}, {}, {}, {}},
                                             {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  tbc::Lattice lat = tbc::build_lattice(pk, kMaterial);
  tbc::add_mirror_conditions(lat, pk, bcs, kMaterial);
  ASSERT_EQ(lat.extra_dofs, 1u);
  const std::size_t line = std::size_t(lat.mirrors[0].line_dof);
  const Solution free_line = solve(lat, bcs, 1e7);
  const double ux = free_line.u[line];
  ASSERT_GT(std::abs(ux), 0.0);
  const tbc::DofMap free_map = tbc::make_dof_map(lat, bcs);
  bcs[1].ux = ux;
  const tbc::DofMap held_map = tbc::make_dof_map(lat, bcs);
  EXPECT_EQ(held_map.reduced, free_map.reduced - 1);
  EXPECT_EQ(held_map.index[line], -1);
  EXPECT_EQ(held_map.prescribed[line], ux);
  const Solution held = solve(lat, bcs, 1e7);
  EXPECT_EQ(held.u[line], ux);
  double du = 0, umax = 0;
  for (std::size_t d = 0; d < lat.dofs(); ++d)
    du = std::max(du, std::abs(held.u[d] - free_line.u[d])), umax = std::max(umax, std::abs(free_line.u[d]));
  EXPECT_LT(du / umax, 1e-9);
}

TEST(MirrorConditions, ExplicitRelaxationAgreesWithImplicit) {
  const tbc::Packing pk = cut_packing(300, 8);
  const std::vector<tbc::BoundaryCondition> bcs = {{BcKind::kMirror, "left", {}, {}, {}, {}},
                                                   {BcKind::kMirror, "bottom", {}, {}, {}, {}},
                                                   {BcKind::kMirrorCoupled, "right", {}, {}, {}, {}}};
  tbc::Lattice lat = tbc::build_lattice(pk, kMaterial);
  tbc::add_mirror_conditions(lat, pk, bcs, kMaterial);
  lengthen_upper_bonds(lat);
  const auto f = tbc::external_forces(lat, {{"top", 0.0, 2e7, true}});
  tbc::ImplicitSolver imp(lat, tbc::make_dof_map(lat, bcs));
  const auto ui = imp.solve(f);
  tbc::ExplicitOptions eo;
  eo.kinematics = tbc::Kinematics::kLinear;
  eo.tolerance = 1e-9;
  eo.max_steps = 1000000;
  tbc::ExplicitSolver ex(lat, tbc::make_dof_map(lat, bcs), eo);
  const auto rr = ex.relax(f);
  ASSERT_TRUE(rr.converged);
  double d2 = 0, n2 = 0;
  for (std::size_t k = 0; k < ui.size(); ++k) {
    d2 += (ex.displacement()[k] - ui[k]) * (ex.displacement()[k] - ui[k]);
    n2 += ui[k] * ui[k];
  }
  EXPECT_LT(std::sqrt(d2 / n2), 1e-4);  // issue 3's agreement criterion for the two routes
}

/// Max |sigma| over particles after a uniform eigenstrain eps on every bond (uniform heating of a
/// single material), relative to E_lattice eps with E_lattice ~ E_mu.
double uniform_eigenstrain_stress(const tbc::Packing& pk, const std::vector<tbc::BoundaryCondition>& bcs,
                                  double eps, std::vector<double>* u_out = nullptr) {
  tbc::Lattice lat = tbc::build_lattice(pk, kMaterial);
  tbc::add_mirror_conditions(lat, pk, bcs, kMaterial);
  for (auto& b : lat.bonds) b.rest_length *= 1 + eps;
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, bcs));
  const auto u = solver.solve(std::vector<double>(lat.dofs(), 0.0));
  std::vector<tbc::BondForces> bf;
  std::vector<double> f;
  tbc::internal_forces(lat, u, tbc::Kinematics::kLinear, f, &bf);
  const auto s = tbc::zhou_stress(lat, u, bf);
  double m = 0;
  for (std::size_t p = 0; p < lat.particles(); ++p) m = std::max({m, std::abs(s.xx[p]), std::abs(s.yy[p]), std::abs(s.xy[p])});
  if (u_out) *u_out = u;
  return m / (kMaterial.at(tbc::kBondCoat).E_mu * eps);
}

TEST(MirrorConditions, UniformEigenstrainOfAFreeCellIsStressFree) {
  const tbc::Packing pk = cut_packing(800, 9);
  const double eps = 1e-2;
  std::vector<double> u;
  const double mirror = uniform_eigenstrain_stress(pk, {{BcKind::kMirror, "left", {}, {}, {}, {}},
                                                        {BcKind::kMirror, "bottom", {}, {}, {}, {}},
                                                        {BcKind::kMirrorCoupled, "right", {}, {}, {}, {}}},
                                                   eps, &u);
  // Theory: u = eps (x - x_min, y - y_min), zero stress. Issue 4's bound: 1e-6 of E eps.
  EXPECT_LT(mirror, 1e-6);
  for (std::size_t p = 0; p < pk.particles(); ++p) {
    EXPECT_NEAR(u[3 * p], eps * (pk.x[p] - pk.domain.x_min), 1e-9 * eps * kW);
    EXPECT_NEAR(u[3 * p + 1], eps * (pk.y[p] - pk.domain.y_min), 1e-9 * eps * kH);
  }
  // Holding the scattered edge discs at zero normal displacement (symmetry / coupled) strains the
  // edge band instead: the reason mirror conditions exist (reported, not a criterion).
  const double held = uniform_eigenstrain_stress(pk, {{BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                                      {BcKind::kSymmetry, "bottom", {}, {}, {}, {}},
                                                      {BcKind::kCoupled, "right", {}, {}, {}, {}}},
                                                 eps);
  std::printf("uniform eigenstrain, max |sigma| / (E_mu eps): mirror %.2e, symmetry/coupled %.2e\n", mirror, held);
}

TEST(MirrorConditions, FreeRigidModesAreNamed) {
  const tbc::Packing pk = cut_packing(200, 10);
  const std::vector<tbc::BoundaryCondition> bcs = {{BcKind::kMirror, "left", {}, {}, {}, {}}};
  tbc::Lattice lat = tbc::build_lattice(pk, kMaterial);
  tbc::add_mirror_conditions(lat, pk, bcs, kMaterial);
  try {
    tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, bcs));
    FAIL() << "a mirror on the left alone leaves y free";
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("translation in y"), std::string::npos) << e.what();
  }
  // A mirror condition without its mirror bonds is an error, not a silently free edge.
  const tbc::Lattice bare = tbc::build_lattice(pk, kMaterial);
  EXPECT_THROW(tbc::make_dof_map(bare, bcs), tbc::InputError);
}

}  // namespace
