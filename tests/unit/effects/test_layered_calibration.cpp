// stress_calibration = "uniform_states" on layered bodies and in plane strain
// (norton_creep/stress_calibration.hpp): the reference states are solved on a homogeneous copy of
// the lattice per layer (every bond with that layer's beam), and particle i takes M_i from its own
// layer's copy; plane strain corrects the in-plane reading and takes sigma_zz from it.
// - Layered patch test: three layers of one material under different labels, a left mirror line,
//   a uniform (sxx, syy) state read in every particle.
// - Each particle's correction is its own layer's copy's: three layers of different r_mu give, per
//   particle, the correction of the single-layer body of its layer; a relabel (oxide growth) takes
//   the new layer's, solving that copy when the layer is new.
// - A bilayer of different materials is accepted, with finite C_i and det C_i > 0.
// - Plane strain: the uniform tensile creep case (n = 1 and 3) within the 1 % of plane stress.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "norton_creep/stress_calibration.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/effects/effect.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/packing/bond_network.hpp"
#include "tbc/packing/domain.hpp"
#include "tbc/solver/boundary.hpp"
#include "tbc/solver/implicit.hpp"
#include "effects_test_util.hpp"
#include "validation/creep_cases.hpp"

namespace {
using namespace tbc;

/// A 10 x 10 um box of `particles` discs in three flat layers (BC below 3.3 um, TGO to 6.7 um, TC
/// above).
Packing three_layers(int particles, std::uint64_t seed) {
  PackOptions opt;
  opt.rcp.particles = particles;
  opt.rcp.seed = seed;
  return make_packing(*make_layered_domain(1e-5, 1e-5, {InterfaceCurve{3.3e-6, 0, 1, 0}, InterfaceCurve{6.7e-6, 0, 1, 0}},
                                           {kBondCoat, kOxide, kTopCoat}),
                      opt);
}

/// Zhou's stress of `lat` (default areas) at u, with the reference branch vectors (as the time
/// loop reads it: small strain; the deformed ones add a term of the order of the strain).
ParticleStress reading(const Lattice& lat, const std::vector<double>& u) {
  std::vector<double> f;
  std::vector<BondForces> bf;
  internal_forces(lat, u, Kinematics::kLinear, f, &bf);
  return zhou_stress(lat, std::vector<double>(u.size(), 0.0), bf);
}

// Three labels, one beam (E_mu and r_mu equal): the body is homogeneous, so a uniform traction
// state is uniform in every layer, and the layered calibration (one copy: equal r_mu) must read it
// in every particle. A left mirror line (the TBC cell's) so that the copy's mirror bonds keep their
// section share. State: sxx = 3, syy = -1 MPa, centred side tractions, the mirror line fixed and uy
// held at the particle nearest to its middle (the reference states' supports). Tolerance 1e-8 of
// the largest stress: the solves' round-off (the reading is exact by construction); without the
// correction the particles read the state with the Zhou scatter, asserted above 5 % so that the
// comparison can tell.
TEST(LayeredCalibration, PatchTestReadsAUniformStateInEveryLayer) {
  const Packing pk = three_layers(1500, 5);
  const MicroMaterial beam{1e11, 0.5, 1.0};
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, beam}, {kOxide, beam}, {kTopCoat, beam}};
  Lattice lat = build_lattice(pk, micro);
  add_mirror_bonds(lat, micro, "left", false, mirror_bond_pairs(pk.x, pk.y, pk.radius, 0, lat.x_min, pk.generator.gap_tolerance));
  int count[4] = {0, 0, 0, 0};
  for (std::uint8_t l : lat.layer) ++count[l];
  ASSERT_GT(count[kBondCoat], 300);
  ASSERT_GT(count[kOxide], 300);
  ASSERT_GT(count[kTopCoat], 300);

  const double sxx = 3e6, syy = -1e6, H = lat.y_max - lat.y_min, W = lat.x_max - lat.x_min, t = lat.thickness;
  std::ostringstream at;
  at.precision(17);
  at << "nearest:" << lat.x_min << "," << 0.5 * (lat.y_min + lat.y_max);
  const DofMap map = make_dof_map(lat, {{BcKind::kMirror, "left", {}, {}, {}, {}}, {BcKind::kPrescribed, at.str(), {}, {}, 0.0, {}}});
  const std::vector<double> f = external_forces(
      lat, {{"right", sxx * H * t, 0, false, true}, {"bottom", 0, -syy * W * t, false, true}, {"top", 0, syy * W * t, false, true}});
  ImplicitSolver solver(lat, map);
  const std::vector<double> u = solver.solve(f, 1.0);
  ParticleStress st = reading(lat, u);

  UniformStateCalibration cal;
  cal.prepare(lat, micro);
  cal.update(lat, st.omega, HaloSmoothing());
  EXPECT_EQ(cal.copies(), 1u);  // one r_mu, one copy
  double raw_miss = 0;
  for (std::size_t p = 0; p < lat.particles(); ++p)
    raw_miss = std::max(raw_miss, std::max(std::abs(st.xx[p] - sxx), std::abs(st.yy[p] - syy)) / sxx);
  cal.apply(st);
  double miss[4] = {0, 0, 0, 0};
  // Discs with a rank-deficient response (one bond, or two in line) carry no stress state and
  // stay as read, and so do those of a gain above 10: 91 of 1500 here, without the halo
  // (asserted below 8 %).
  EXPECT_LT(double(cal.uncorrected()), 0.08 * double(lat.particles()));
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    if (!cal.corrects(p)) continue;
    const double e = std::max({std::abs(st.xx[p] - sxx), std::abs(st.yy[p] - syy), std::abs(st.xy[p])}) / sxx;
    miss[lat.layer[p]] = std::max(miss[lat.layer[p]], e);
  }
  std::printf("%zu of %zu discs uncorrected; uncorrected reading %.3g; corrected BC %.3g TGO %.3g TC %.3g\n", cal.uncorrected(), lat.particles(), raw_miss, miss[kBondCoat], miss[kOxide], miss[kTopCoat]);
  EXPECT_GT(raw_miss, 0.05);
  for (std::uint8_t l : {kBondCoat, kOxide, kTopCoat}) EXPECT_LT(miss[l], 1e-8) << layer_name(l);
}

/// C_i of every particle of `lat` with the calibration of `micro`, no halo, default areas.
std::vector<std::array<double, 9>> corrections(const Lattice& lat, const std::map<std::uint8_t, MicroMaterial>& micro,
                                               UniformStateCalibration& cal) {
  cal.prepare(lat, micro);
  const ParticleStress st = reading(lat, std::vector<double>(lat.dofs(), 0.0));
  cal.update(lat, st.omega, HaloSmoothing());
  std::vector<std::array<double, 9>> c(lat.particles());
  for (std::size_t p = 0; p < lat.particles(); ++p) c[p] = cal.correction(p);
  return c;
}

double largest_difference(const std::array<double, 9>& a, const std::array<double, 9>& b) {
  double d = 0;
  for (std::size_t k = 0; k < 9; ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

// Three layers of different r_mu (0.5, 0.3, 0.7; E_mu differing too, which M_i does not see):
// each particle's C_i must be that of the single-layer body of its own layer on the same packing
// (the lattice relabelled, build_lattice's sections), to 1e-9 (the copies' sections are rebuilt
// with beam_section directly, the single-layer body's through series_modulus(E, E): a last-bit
// difference, amplified by the solves). The layers' beams differ enough that another layer's
// correction is asserted to differ by more than 1e-3 somewhere, so the comparison can tell.
// Then oxide growth's relabel: top-coat particles turned into a fourth beam (layer 4, r_mu 0.4,
// new to the body) take that body's correction on the next update, and one more copy is solved.
TEST(LayeredCalibration, EachParticleTakesItsOwnLayersCopy) {
  const Packing pk = three_layers(1200, 9);
  const std::map<std::uint8_t, MicroMaterial> micro = {
      {kBondCoat, {1e11, 0.5, 1.0}}, {kOxide, {3e11, 0.3, 1.0}}, {kTopCoat, {4e10, 0.7, 1.0}}, {4, {2e11, 0.4, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  UniformStateCalibration layered;
  const auto c = corrections(lat, micro, layered);
  EXPECT_EQ(layered.copies(), 3u);
  std::map<std::uint8_t, std::vector<std::array<double, 9>>> single;
  for (std::uint8_t l : {std::uint8_t(kBondCoat), std::uint8_t(kOxide), std::uint8_t(kTopCoat), std::uint8_t(4)}) {
    Packing one = pk;
    for (auto& v : one.layer) v = l;
    const Lattice lone = build_lattice(one, micro);
    UniformStateCalibration cal;
    single[l] = corrections(lone, micro, cal);
    EXPECT_EQ(cal.copies(), 1u);
  }
  double own = 0, other = 0;
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    const std::uint8_t l = lat.layer[p], o = l == kBondCoat ? kOxide : kBondCoat;
    own = std::max(own, largest_difference(c[p], single[l][p]));
    other = std::max(other, largest_difference(c[p], single[o][p]));
  }
  std::printf("own layer's copy: %.3g, another layer's: %.3g\n", own, other);
  EXPECT_LT(own, 1e-9);
  EXPECT_GT(other, 1e-3);

  // Relabel the lowest top-coat particles (the growth front) to layer 4.
  std::vector<std::size_t> turned;
  for (std::size_t p = 0; p < lat.particles(); ++p)
    if (lat.layer[p] == kTopCoat && lat.y0[p] < 7.5e-6) lat.layer[p] = 4, turned.push_back(p);
  ASSERT_GT(turned.size(), 20u);
  layered.update(lat, reading(lat, std::vector<double>(lat.dofs(), 0.0)).omega, HaloSmoothing());
  EXPECT_EQ(layered.copies(), 4u);
  double turned_miss = 0, kept_miss = 0;
  for (std::size_t p : turned) turned_miss = std::max(turned_miss, largest_difference(layered.correction(p), single[4][p]));
  for (std::size_t p = 0; p < lat.particles(); ++p)
    if (lat.layer[p] != 4) kept_miss = std::max(kept_miss, largest_difference(layered.correction(p), c[p]));
  EXPECT_LT(turned_miss, 1e-9);
  EXPECT_LT(kept_miss, 1e-12);  // the others' corrections do not change (no halo)
}

// A bilayer of different materials (BC 100 GPa, r_mu 0.5 / TC 50 GPa, r_mu 0.3), the case the
// calibration refused before: norton_creep accepts it, and every C_i is finite with det C_i > 0
// (an inverted one would turn a particle's creep against its stress). Plane strain is accepted
// too; boundary_stress = "love_weber" is still refused (its boundary term is a reading the
// reference states do not have).
TEST(LayeredCalibration, BilayerOfDifferentMaterialsIsAcceptedWithPositiveCorrections) {
  const Packing pk = test::rectangle_packing(1e-5, 1e-5, 800, 7, 5e-6);
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {1e11, 0.5, 1.0}}, {kTopCoat, {5e10, 0.3, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  UniformStateCalibration cal;
  const auto c = corrections(lat, micro, cal);
  EXPECT_EQ(cal.copies(), 2u);
  double det_min = 1e300, det_max = 0;
  for (const auto& a : c) {
    for (double v : a) ASSERT_TRUE(std::isfinite(v));
    const double d = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data()).determinant();
    det_min = std::min(det_min, d), det_max = std::max(det_max, d);
  }
  std::printf("det C_i in [%.3g, %.3g]\n", det_min, det_max);
  EXPECT_GT(det_min, 0.0);

  MaterialSet mats;
  mats.add(test::constant_layer("BC", kBondCoat, 1e11, 0.3, 0, 1e-13, 1));
  mats.add(test::constant_layer("TC", kTopCoat, 5e10, 0.2, 0, 1e-13, 1));
  for (int k = 0; k < 3; ++k) {
    EffectContext ctx;
    ctx.lattice = &lat;
    ctx.materials = &mats;
    ctx.micro = micro;
    ctx.plane_strain = k == 1;
    auto fx = make_effect("norton_creep", std::string("stress_calibration = \"uniform_states\"") +
                                              (k == 2 ? "\nboundary_stress = \"love_weber\"" : ""));
    if (k < 2) {
      EXPECT_NO_THROW(fx->init(ctx)) << (k ? "plane strain" : "plane stress");
    } else {
      try {
        fx->init(ctx);
        ADD_FAILURE() << "love_weber was accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("zhou"), std::string::npos) << e.what();
      }
    }
  }
}

// Plane strain, the patch-test configuration (calibrated_options, 1000 discs, seed 3): uniform
// tensile creep, constant load, n = 1 and n = 3, against the plane-strain material point (sigma_zz
// from eps_zz = 0, relaxing by creep to sigma_xx / 2 within 1 / (E B) at n = 1): the same 1 % as
// plane stress (x and y, and the displacement measures, which see the in-plane eigenstrain
// eps^c + nu eps_zz^c). The plane-stress theory differs from it by more than 10 % (steady rate
// 3/4 B s against B s at n = 1), so the bound tells the two apart.
TEST(LayeredCalibration, PlaneStrainTensileCreepWithinOnePercent) {
  validation::CreepCaseOptions o = validation::calibrated_options(1000);
  o.plane_strain = true;
  for (double n : {1.0, 3.0}) {
    const auto r = validation::tensile_creep("constant", n, o);
    std::printf("%s: max_rel_error x %.3g y %.3g, displacement x %.3g y %.3g, edge %.3g, %zu steps, %.2f s\n",
                r.name.c_str(), r.max_rel_error_x, r.max_rel_error_y, r.disp_rel_error_x, r.disp_rel_error_y,
                r.edge_rel_error, r.report.steps, r.wall_seconds);
    EXPECT_LT(r.max_rel_error_x, 0.01) << "n = " << n;
    EXPECT_LT(r.max_rel_error_y, 0.01) << "n = " << n;
    EXPECT_LT(r.disp_rel_error_x, 0.01) << "n = " << n;
    EXPECT_LT(r.disp_rel_error_y, 0.01) << "n = " << n;
    EXPECT_LT(r.edge_rel_error, 0.01) << "n = " << n;
    validation::CreepCaseOptions ps = o;
    ps.plane_strain = false;
    ps.particles = 200;  // the plane-stress theory only (it does not depend on the packing)
    const auto plane_stress = validation::tensile_creep("constant", n, ps);
    EXPECT_GT(std::abs(plane_stress.theory_x.back() / r.theory_x.back() - 1), 0.1) << "n = " << n;
  }
}

}  // namespace
