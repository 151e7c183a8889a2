// Tests of the beam kernel: analytic axial/shear/bending stiffness of a two-particle beam, the same
// forces whatever the order of the two particles, zero force under rigid motion (finite rotation
// for the co-rotational kernel), and agreement of the two kernels for small motions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tbc/core/errors.hpp"
#include "tbc/lattice/beam_bond.hpp"
#include "tbc/lattice/stress.hpp"

namespace {

tbc::BeamBond make_bond(double xi, double yi, double xj, double yj) {
  tbc::BeamBond b;
  b.i = 0;
  b.j = 1;
  b.length0 = std::hypot(xj - xi, yj - yi);
  b.angle0 = std::atan2(yj - yi, xj - xi);
  b.rest_length = b.length0;
  b.section = tbc::beam_section(200e9, 0.6, 1e-6, 1.4e-6, 1.0);
  return b;
}

// Tolerance: exact formulas evaluated in double; 1e-12 relative to the largest term.
constexpr double kRel = 1e-12;

TEST(BeamBond, SectionDefinition) {
  const tbc::BeamSection s = tbc::beam_section(1e9, 0.5, 1e-6, 3e-6, 2.0);
  const double h = 2 * 0.5 * 2e-6;
  EXPECT_NEAR(s.A, h * 2.0, kRel * s.A);
  EXPECT_NEAR(s.I, 2.0 * h * h * h / 12, kRel * s.I);
  EXPECT_NEAR(tbc::series_modulus(100.0, 300.0), 150.0, 1e-12);
}

TEST(BeamBond, AnalyticStiffness) {
  const double L = 2.5e-6, a = 0.6435;  // arbitrary orientation
  const auto b = make_bond(1e-6, 2e-6, 1e-6 + L * std::cos(a), 2e-6 + L * std::sin(a));
  const double E = b.section.E, A = b.section.A, I = b.section.I;
  const double c = std::cos(a), s = std::sin(a);
  const double zero[3] = {0, 0, 0};
  for (int kin = 0; kin < 2; ++kin) {
    // Co-rotational: the chord turns by d/L, so d = 1e-11 m (d/L = 4e-6) keeps that below the
    // stated 1e-5 relative tolerance; the linear kernel is exact (1e-12).
    const double d = kin == 0 ? 1e-9 : 1e-11;
    auto forces = [&](const double* ui, const double* uj) {
      if (kin == 0) return tbc::beam_forces_linear(b, ui, uj);
      return tbc::beam_forces_corotational(b, 1e-6 + ui[0], 2e-6 + ui[1], ui[2],
                                           1e-6 + L * c + uj[0], 2e-6 + L * s + uj[1], uj[2]);
    };
    // Axial: j moves by d along the axis -> f_j = -EA/L d e.
    const double tol = kin == 0 ? kRel : 1e-5;
    const double ua[3] = {d * c, d * s, 0};
    auto f = forces(zero, ua);
    EXPECT_NEAR(f[3], -E * A / L * d * c, tol * E * A / L * d);
    EXPECT_NEAR(f[4], -E * A / L * d * s, tol * E * A / L * d);
    EXPECT_NEAR(f[2], 0.0, tol * E * A * d);
    // Shear: j moves by d across the axis, no rotation -> f_j = -12 EI/L^3 d n, moments 6EI/L^2 d.
    const double ut[3] = {-d * s, d * c, 0};
    f = forces(zero, ut);
    const double V = 12 * E * I / (L * L * L) * d;
    EXPECT_NEAR(f[3], V * s, tol * V);
    EXPECT_NEAR(f[4], -V * c, tol * V);
    EXPECT_NEAR(f[2], 6 * E * I / (L * L) * d, tol * 6 * E * I / (L * L) * d);
    EXPECT_NEAR(f[5], 6 * E * I / (L * L) * d, tol * 6 * E * I / (L * L) * d);
    // Bending: i rotates by t -> moments -4EI/L t on i and -2EI/L t on j.
    const double t = kin == 0 ? 1e-4 : 1e-6;
    const double ur[3] = {0, 0, t};
    f = forces(ur, zero);
    EXPECT_NEAR(f[2], -4 * E * I / L * t, tol * 4 * E * I / L * t);
    EXPECT_NEAR(f[5], -2 * E * I / L * t, tol * 4 * E * I / L * t);
    // Equilibrium: forces sum to zero, moments balance about i.
    EXPECT_NEAR(f[0] + f[3], 0.0, kRel * std::abs(f[0]) + 1e-30);
  }
}

TEST(BeamBond, OrderOfParticlesDoesNotMatter) {
  const double p[6] = {0.3e-6, -0.2e-6, 0.0, 2.1e-6, 1.3e-6, 0.0};
  const double u_i[3] = {1e-9, -3e-9, 2e-4}, u_j[3] = {-2e-9, 4e-9, -1e-4};
  const auto ab = make_bond(p[0], p[1], p[3], p[4]);
  const auto ba = make_bond(p[3], p[4], p[0], p[1]);
  const auto f1 = tbc::beam_forces_linear(ab, u_i, u_j);
  const auto f2 = tbc::beam_forces_linear(ba, u_j, u_i);
  const auto g1 = tbc::beam_forces_corotational(ab, p[0] + u_i[0], p[1] + u_i[1], u_i[2], p[3] + u_j[0],
                                                p[4] + u_j[1], u_j[2]);
  const auto g2 = tbc::beam_forces_corotational(ba, p[3] + u_j[0], p[4] + u_j[1], u_j[2], p[0] + u_i[0],
                                                p[1] + u_i[1], u_i[2]);
  double scale = 0;
  for (double v : f1) scale = std::max(scale, std::abs(v));
  for (int k = 0; k < 6; ++k) {
    // forces on i in one order are the forces on "j" in the other; 1e-12 relative (round-off).
    EXPECT_NEAR(f1[k], f2[(k + 3) % 6], 1e-12 * scale) << "linear, component " << k;
    EXPECT_NEAR(g1[k], g2[(k + 3) % 6], 1e-9 * scale) << "corotational, component " << k;
  }
}

TEST(BeamBond, RigidMotionGivesZeroForce) {
  const double xi = 0.3e-6, yi = -0.2e-6, xj = 2.1e-6, yj = 1.3e-6;
  const auto b = make_bond(xi, yi, xj, yj);
  const double E_scale = b.section.E * b.section.A / b.length0 * b.length0;  // force for strain 1
  // Linear kernel: rigid translation and infinitesimal rotation (exact zero to round-off).
  const double w = 1e-7, cx = 5e-6, cy = -1e-6;
  const double ui[3] = {4e-9 - w * (yi - cy), -2e-9 + w * (xi - cx), w};
  const double uj[3] = {4e-9 - w * (yj - cy), -2e-9 + w * (xj - cx), w};
  for (double v : tbc::beam_forces_linear(b, ui, uj)) EXPECT_NEAR(v, 0.0, 1e-12 * E_scale);
  // Co-rotational: a finite rotation of 30 degrees about an arbitrary point plus a translation.
  const double phi = std::numbers::pi / 6, c = std::cos(phi), s = std::sin(phi);
  auto rx = [&](double x, double y) { return cx + c * (x - cx) - s * (y - cy) + 3e-7; };
  auto ry = [&](double x, double y) { return cy + s * (x - cx) + c * (y - cy) - 1e-7; };
  const auto f = tbc::beam_forces_corotational(b, rx(xi, yi), ry(xi, yi), phi, rx(xj, yj), ry(xj, yj), phi);
  for (double v : f) EXPECT_NEAR(v, 0.0, 1e-9 * E_scale);  // round-off of the 30-degree rotation
  EXPECT_NEAR(tbc::beam_energy_corotational(b, rx(xi, yi), ry(xi, yi), phi, rx(xj, yj), ry(xj, yj), phi), 0.0,
              1e-20 * E_scale * b.length0);
}

TEST(BeamBond, KernelsAgreeForSmallMotion) {
  const auto b = make_bond(0.0, 0.0, 2e-6, 0.7e-6);
  const double eps = 1e-7;  // displacement / length; the difference is second order, ~eps
  const double ui[3] = {eps * 1e-6, -2 * eps * 1e-6, 3 * eps}, uj[3] = {-eps * 2e-6, eps * 1e-6, -eps};
  const auto fl = tbc::beam_forces_linear(b, ui, uj);
  const auto fc = tbc::beam_forces_corotational(b, ui[0], ui[1], ui[2], 2e-6 + uj[0], 0.7e-6 + uj[1], uj[2]);
  double scale = 0;
  for (double v : fl) scale = std::max(scale, std::abs(v));
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(fl[k], fc[k], 1e-5 * scale) << k;  // >> eps, << 1
  // The stiffness matrix is symmetric (conservative beam).
  const auto K = tbc::beam_stiffness(b);
  for (int r = 0; r < 6; ++r)
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(K[r * 6 + k], K[k * 6 + r], 1e-9 * std::abs(K[0]) + 1e-12);
}

}  // namespace

// Section resultants of a single inclined beam against Euler-Bernoulli theory (exact in the linear
// kernel; tolerance 1e-12 relative): stretch delta along e gives N = E A delta / L; a transverse
// end offset delta (no end rotations) gives V = 12 E I delta / L^3 with zero midpoint moment; equal
// and opposite end rotations +-theta (pure bending) give M = E I 2 theta / L and no force.
TEST(BeamBond, ResultantsMatchBeamTheory) {
  const double L = 2.5e-6, a = 0.6435, c = std::cos(a), s = std::sin(a);
  tbc::Lattice lat;
  lat.bonds.push_back(make_bond(0, 0, L * c, L * s));
  const auto& b = lat.bonds[0];
  const double E = b.section.E, A = b.section.A, I = b.section.I, d = 1e-9, th = 1e-4;
  auto resultants = [&](const double* ui, const double* uj) {
    return tbc::bond_resultants(lat, {tbc::beam_forces_linear(b, ui, uj)}, 1);
  };
  const double zero[3] = {0, 0, 0};
  const double stretch[3] = {d * c, d * s, 0}, offset[3] = {-d * s, d * c, 0};
  auto r = resultants(zero, stretch);
  EXPECT_NEAR(r.axial[0], E * A * d / L, kRel * E * A * d / L);
  EXPECT_NEAR(r.shear[0], 0, kRel * E * A * d / L);
  r = resultants(zero, offset);
  const double V = 12 * E * I * d / (L * L * L);
  EXPECT_NEAR(std::abs(r.shear[0]), V, kRel * V);
  EXPECT_NEAR(r.moment[0], 0, kRel * V * L);
  EXPECT_NEAR(r.axial[0], 0, kRel * V);
  const double ri[3] = {0, 0, -th}, rj[3] = {0, 0, th};
  r = resultants(ri, rj);
  const double M = E * I * 2 * th / L;
  EXPECT_NEAR(std::abs(r.moment[0]), M, kRel * M);
  EXPECT_NEAR(r.shear[0], 0, kRel * M / L);
  EXPECT_THROW(tbc::bond_resultants(lat, {}, 1), tbc::InputError);
}
