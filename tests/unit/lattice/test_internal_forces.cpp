// internal_forces against the plain serial scatter it replaced (bond by bond, f_i += fe_i,
// f_j += fe_j or the mirror map): the same bits with the linear kernel (unchanged) and with the
// co-rotational kernel (its vectorised fast form equals the scalar kernel), for ordinary bonds,
// mirror bonds with a fixed and a moving line, bonds beyond the fast form (large chord turns and
// end rotations), and the same bits for 1, 2 and 3 OpenMP threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "tbc/lattice/lattice.hpp"
#include "tbc/packing/pack.hpp"
#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

struct Case {
  tbc::Lattice lat;
  std::vector<double> u;
};

// 15,000 discs (about 34,000 bonds: above the size from which the pass runs in parallel), mirror
// bonds on the left (fixed line) and bottom (moving line), a small random displacement field
// and a few particles displaced and turned far enough for the scalar route.
const Case& make_case() {
  static const Case c = [] {
    tbc::PackOptions opt;
    opt.rcp.particles = 15000;
    opt.rcp.seed = 5;
    const double side = 1e-5 * std::sqrt(15.0);
    const tbc::Packing pk = tbc::make_packing(*tbc::make_rectangle_domain(side, side), opt);
    const std::map<std::uint8_t, tbc::MicroMaterial> mats{{tbc::kBondCoat, {3.9e11, 0.55, 7800}}};
    Case r{tbc::build_lattice(pk, mats), {}};
    const auto& left = r.lat.sets.at("left");
    const auto& bottom = r.lat.sets.at("bottom");
    std::vector<std::pair<std::int32_t, std::int32_t>> lp, bp;
    for (std::size_t q = 0; q + 1 < left.size(); ++q) lp.emplace_back(left[q], left[q]), lp.emplace_back(left[q], left[q + 1]);
    for (std::size_t q = 0; q + 1 < bottom.size(); ++q) bp.emplace_back(bottom[q], bottom[q]), bp.emplace_back(bottom[q + 1], bottom[q]);
    tbc::add_mirror_bonds(r.lat, mats, "left", false, lp);
    tbc::add_mirror_bonds(r.lat, mats, "bottom", true, bp);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> d(-1, 1);
    r.u.resize(r.lat.dofs());
    const double a = 1e-3 * r.lat.mean_radius;
    for (std::size_t k = 0; k < r.u.size(); ++k) r.u[k] = (k % 3 == 2 && k < 3 * r.lat.particles()) ? 1e-3 * d(rng) : a * d(rng);
    for (std::size_t p = 17; p < r.lat.particles(); p += 613) {  // beyond asin(1/32) and pi
      r.u[3 * p] += 0.4 * r.lat.mean_radius;
      r.u[3 * p + 2] += p % 2 ? 3.5 : -0.2;
    }
    return r;
  }();
  return c;
}

// The serial scatter of the former internal_forces, bond by bond.
std::vector<double> serial_scatter(const tbc::Lattice& lat, const std::vector<double>& u, tbc::Kinematics kin) {
  std::vector<double> f(lat.dofs(), 0.0);
  for (const tbc::BeamBond& b : lat.bonds) {
    const double* ui = &u[3 * std::size_t(b.i)];
    const tbc::GhostEnd g = tbc::ghost_end(lat, b, u);
    tbc::BondForces fe;
    if (kin == tbc::Kinematics::kLinear) {
      fe = tbc::beam_forces_linear(b, ui, g.u);
    } else {
      const double r0x = g.x0 - lat.x0[std::size_t(b.i)], r0y = g.y0 - lat.y0[std::size_t(b.i)];
      fe = tbc::detail::corotational_relative(b, r0x, r0y, r0x + (g.u[0] - ui[0]), r0y + (g.u[1] - ui[1]), ui[2],
                                              g.u[2]);
    }
    double* fi = &f[3 * std::size_t(b.i)];
    fi[0] += fe[0], fi[1] += fe[1], fi[2] += fe[2];
    double* fj = &f[3 * std::size_t(b.j)];
    if (b.mirror < 0) {
      fj[0] += fe[3], fj[1] += fe[4], fj[2] += fe[5];
    } else {
      const tbc::MirrorLine& m = lat.mirrors[std::size_t(b.mirror)];
      fj[0] += m.axis == 0 ? -fe[3] : fe[3];
      fj[1] += m.axis == 1 ? -fe[4] : fe[4];
      fj[2] -= fe[5];
      if (m.line_dof >= 0) f[std::size_t(m.line_dof)] += 2 * fe[3 + m.axis];
    }
  }
  return f;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(InternalForces, CaseCoversEveryRoute) {
  const Case& c = make_case();
  ASSERT_GT(c.lat.bonds.size(), 32768u);
  std::size_t mirror = 0, big_turn = 0;
  for (const tbc::BeamBond& b : c.lat.bonds) {
    mirror += b.mirror >= 0;
    const tbc::GhostEnd g = tbc::ghost_end(c.lat, b, c.u);
    const double r0x = g.x0 - c.lat.x0[std::size_t(b.i)], r0y = g.y0 - c.lat.y0[std::size_t(b.i)];
    const double dx = r0x + g.u[0] - c.u[3 * std::size_t(b.i)], dy = r0y + g.u[1] - c.u[3 * std::size_t(b.i) + 1];
    big_turn += std::abs(r0x * dy - r0y * dx) > tbc::detail::kAsinSmallMax * b.length0 * std::hypot(dx, dy);
  }
  EXPECT_GT(mirror, 20u);
  EXPECT_GT(big_turn, 5u);
  EXPECT_EQ(c.lat.extra_dofs, 1u);
}

TEST(InternalForces, SameBitsAsSerialScatter) {
  const Case& c = make_case();
  for (auto kin : {tbc::Kinematics::kLinear, tbc::Kinematics::kCorotational}) {
    std::vector<double> f;
    std::vector<tbc::BondForces> bf;
    tbc::internal_forces(c.lat, c.u, kin, f, &bf);
    const auto ref = serial_scatter(c.lat, c.u, kin);
    EXPECT_TRUE(same_bits(f, ref)) << (kin == tbc::Kinematics::kLinear ? "linear" : "corotational");
    double fmax = 0;
    for (double v : ref) fmax = std::max(fmax, std::abs(v));
    EXPECT_GT(fmax, 0.0);
    // the per-bond output is the kernel's, bond by bond
    for (std::size_t k = 0; k < c.lat.bonds.size(); k += 97) {
      const tbc::BeamBond& b = c.lat.bonds[k];
      const double* ui = &c.u[3 * std::size_t(b.i)];
      const tbc::GhostEnd g = tbc::ghost_end(c.lat, b, c.u);
      if (kin == tbc::Kinematics::kLinear) {
        const auto fe = tbc::beam_forces_linear(b, ui, g.u);
        EXPECT_EQ(std::memcmp(fe.data(), bf[k].data(), sizeof fe), 0) << "bond " << k;
      }
    }
  }
}

TEST(InternalForces, CorotationalMatchesPublicKernel) {
  // internal_forces takes the reference chord from the reference positions, the public kernel
  // from angle0 and length0, and absolute end positions (the chord x_j - x_i of two coordinates
  // of the domain's size loses some 1e-20 m of the elongation): the same to that round-off.
  const Case& c = make_case();
  std::vector<double> f;
  std::vector<tbc::BondForces> bf;
  tbc::internal_forces(c.lat, c.u, tbc::Kinematics::kCorotational, f, &bf);
  for (std::size_t k = 0; k < c.lat.bonds.size(); ++k) {
    const tbc::BeamBond& b = c.lat.bonds[k];
    const double* ui = &c.u[3 * std::size_t(b.i)];
    const tbc::GhostEnd g = tbc::ghost_end(c.lat, b, c.u);
    const auto fe = tbc::beam_forces_corotational(b, c.lat.x0[std::size_t(b.i)] + ui[0], c.lat.y0[std::size_t(b.i)] + ui[1],
                                                  ui[2], g.x0 + g.u[0], g.y0 + g.u[1], g.u[2]);
    // in units of the force at unit strain E A (moments: E A L0): a strain of 1e-12
    const double EA = b.section.E * b.section.A;
    for (int q = 0; q < 6; ++q)
      ASSERT_NEAR(bf[k][std::size_t(q)], fe[std::size_t(q)], 1e-12 * EA * (q % 3 == 2 ? b.length0 : 1.0))
          << "bond " << k << " component " << q;
  }
}

TEST(InternalForces, SameBitsForAnyThreadCount) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#else
  const Case& c = make_case();
  const int before = omp_get_max_threads();
  for (auto kin : {tbc::Kinematics::kLinear, tbc::Kinematics::kCorotational}) {
    std::vector<double> f1, fn;
    std::vector<tbc::BondForces> b1, bn;
    omp_set_num_threads(1);
    tbc::internal_forces(c.lat, c.u, kin, f1, &b1);
    for (int t : {2, 3}) {
      omp_set_num_threads(t);
      tbc::internal_forces(c.lat, c.u, kin, fn, &bn);
      EXPECT_TRUE(same_bits(f1, fn)) << t << " threads";
      EXPECT_EQ(std::memcmp(b1.data(), bn.data(), b1.size() * sizeof(tbc::BondForces)), 0) << t << " threads";
    }
  }
  omp_set_num_threads(before);
#endif
}

TEST(InternalForces, NonFiniteForceNamesTheFirstBond) {
  Case c = make_case();
  c.u[3 * std::size_t(c.lat.bonds[20000].i)] = std::nan("");
  std::vector<double> f;
  std::size_t first = c.lat.bonds.size();
  for (std::size_t k = 0; k < c.lat.bonds.size(); ++k)
    if (c.lat.bonds[k].i == c.lat.bonds[20000].i || c.lat.bonds[k].j == c.lat.bonds[20000].i) first = std::min(first, k);
  try {
    tbc::internal_forces(c.lat, c.u, tbc::Kinematics::kCorotational, f);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("bond " + std::to_string(first) + " "), std::string::npos) << e.what();
  }
}

TEST(InternalForces, TopologyChangeIsSeen) {
  // The gather order is cached per lattice topology; a changed bond list must not reuse it.
  Case c = make_case();
  std::vector<double> f;
  tbc::internal_forces(c.lat, c.u, tbc::Kinematics::kCorotational, f);
  std::swap(c.lat.bonds[10].j, c.lat.bonds[2000].j);
  std::swap(c.lat.bonds[10].length0, c.lat.bonds[2000].length0);
  tbc::internal_forces(c.lat, c.u, tbc::Kinematics::kLinear, f);
  EXPECT_TRUE(same_bits(f, serial_scatter(c.lat, c.u, tbc::Kinematics::kLinear)));
  // The linear kernel keeps cos/sin of the reference directions with the gather: a turned
  // reference direction (same ends) must be seen too.
  c.lat.bonds[77].angle0 += 0.3;
  tbc::internal_forces(c.lat, c.u, tbc::Kinematics::kLinear, f);
  EXPECT_TRUE(same_bits(f, serial_scatter(c.lat, c.u, tbc::Kinematics::kLinear)));
}

}  // namespace
