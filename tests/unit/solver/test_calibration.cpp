// Calibration check (issue 3): the stored fit data/calibration/rcp_s0.3.json, averaged over packings of
// seeds 1-3, gives on a fresh packing of another seed the target E within 2 % and nu within 0.02;
// a nu outside the reachable range is an InputError.
#include <gtest/gtest.h>

#include <cstdio>

#include "tbc/core/errors.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/solver/calibration.hpp"
#include "tbc/solver/verification.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/solver/implicit.hpp"
#include <sstream>

namespace {

const char* kFile = TBC_SOURCE_DIR "/data/calibration/rcp_s0.3.json";

TEST(Calibration, FreshPackingHitsTargets) {
  const tbc::Calibration cal = tbc::read_calibration(kFile);
  tbc::PackOptions opt;
  opt.rcp.particles = cal.particles;
  opt.rcp.seed = cal.seed + std::uint64_t(cal.packings) + 10;  // none of the calibration's seeds
  const tbc::Packing pk = tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 1e-5), opt);
  for (double nu : {0.15, 0.2, 0.25}) {
    if (nu < cal.nu_min || nu > cal.nu_max) continue;
    const double E = 183e9;
    const tbc::MicroMaterial m = tbc::micro_from_macro(cal, E, nu, 1.0);
    const tbc::TensileResult t = tbc::tensile_test(tbc::build_lattice(pk, {{tbc::kBondCoat, m}}));
    std::printf("calibration check, seed %llu: nu target %.2f -> E rel error %.4f, nu %.4f\n",
                (unsigned long long)opt.rcp.seed, nu, t.E / E - 1, t.nu);
    EXPECT_NEAR(t.E, E, 0.02 * E) << "nu target " << nu;  // issue 3: within 2 %
    EXPECT_NEAR(t.nu, nu, 0.02);                           // issue 3: within 0.02
  }
}

TEST(Calibration, NuOutsideRangeIsAnError) {
  const tbc::Calibration cal = tbc::read_calibration(kFile);
  EXPECT_THROW(tbc::micro_from_macro(cal, 1e9, cal.nu_max + 0.01, 1.0), tbc::InputError);
  EXPECT_THROW(tbc::micro_from_macro(cal, 1e9, cal.nu_min - 0.01, 1.0), tbc::InputError);
  // The fit reproduces its own samples (cubic through ~10 smooth points): 1 % on E_mu/E, 0.01 on r_mu.
  for (std::size_t k = 0; k < cal.samples_nu.size(); ++k) {
    EXPECT_NEAR(tbc::q_ratio(cal, cal.samples_r_mu[k]), cal.samples_ratio[k], 0.01 * cal.samples_ratio[k]);
    EXPECT_NEAR(tbc::polynomial(cal.P, cal.samples_nu[k]), cal.samples_r_mu[k], 0.01);
  }
}

}  // namespace

namespace {

TEST(Calibration, TensionAndPureShearOfCalibratedPacking) {
  const tbc::Calibration cal = tbc::read_calibration(kFile);
  tbc::PackOptions opt;
  opt.rcp.particles = 4000;
  opt.rcp.seed = 21;  // not a calibration seed
  const tbc::Packing pk = tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 1e-5), opt);
  tbc::ElasticCheckOptions o;
  o.E = 183e9;
  o.nu = 0.25;
  o.run_explicit = false;  // the explicit comparison is in test_explicit and the validation pipeline
  const nlohmann::json j = tbc::elastic_check(pk, cal, o);
  std::printf("elastic check seed 21: %s\n", j.dump().c_str());
  EXPECT_LT(j["E_rel_error"].get<double>(), 0.02);                     // issue 3: 2 %
  EXPECT_LT(j["nu_abs_error"].get<double>(), 0.02);                    // issue 3: 0.02
  EXPECT_LT(j["shear_modulus_rel_error"].get<double>(), 0.02);         // G = E / (2 (1 + nu)), 2 %
  EXPECT_LT(j["tension_strip_stress_rel_error"].get<double>(), 0.01);  // issue 3: traction within 1 %
}

}  // namespace

namespace {

// The beam section scales with the end radii (h = r_mu (r_i + r_j)), so a uniform packing's
// calibration should hold locally on a graded one: a single-material block graded towards a wavy
// line (discs half the far-field size on it, blending over 2 um) reads E, nu and G within the
// tolerances the uniform packing of the same count meets.
TEST(Calibration, GradedPackingMeetsTheUniformTolerances) {
  const tbc::Calibration cal = tbc::read_calibration(kFile);
  tbc::PackOptions opt;
  opt.rcp.particles = 4000;
  opt.rcp.seed = 21;  // not a calibration seed
  opt.grading = tbc::parse_grading("2,2e-6", "grading");
  const auto domain = tbc::make_layered_domain(1e-5, 1e-5, {{5e-6, 1.5e-6, 1e-5, 0}}, {tbc::kBondCoat, tbc::kBondCoat});
  const tbc::Packing pk = tbc::make_packing(*domain, opt);
  ASSERT_EQ(pk.particles(), 4000u);
  tbc::ElasticCheckOptions o;
  o.E = 183e9;
  o.nu = 0.25;
  o.run_explicit = false;
  const nlohmann::json j = tbc::elastic_check(pk, cal, o);
  std::printf("elastic check, graded 2 over 2 um, seed 21: %s\n", j.dump().c_str());
  EXPECT_LT(j["E_rel_error"].get<double>(), 0.02);
  EXPECT_LT(j["nu_abs_error"].get<double>(), 0.02);
  EXPECT_LT(j["shear_modulus_rel_error"].get<double>(), 0.02);
  EXPECT_LT(j["tension_strip_stress_rel_error"].get<double>(), 0.01);
}

}  // namespace

namespace {

// Locally, too: under tension along a grading line (the zones in parallel) each band's stress over
// its own fitted strain, the band's modulus, is the target's. Measured 1.053, 1.021, 1.033, 0.961
// (fine strip to far field; ratio 3 over 1.5 um, seed 22); the uniform packing's bands scatter
// by 1.6-3.8 % in the same test, so the bound is 8 %: no zone is markedly softer or stiffer.
TEST(Calibration, GradedZonesCarryTheUniformStress) {
  const tbc::Calibration cal = tbc::read_calibration(kFile);
  tbc::PackOptions opt;
  opt.rcp.particles = 6000;
  opt.rcp.seed = 22;
  opt.grading = tbc::parse_grading("3,1.5e-6", "grading");
  const auto domain = tbc::make_layered_domain(1e-5, 1e-5, {{5e-6, 0, 1e-5, 0}}, {tbc::kBondCoat, tbc::kBondCoat});
  const tbc::Packing pk = tbc::make_packing(*domain, opt);
  const double E = 183e9, nu = 0.25;
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, tbc::micro_from_macro(cal, E, nu, 1.0)}});
  const double ymid = 5e-6;
  std::ostringstream pin;
  pin.precision(17);
  pin << "nearest:" << lat.x_min << "," << ymid;
  const std::vector<tbc::BoundaryCondition> bcs = {{tbc::BcKind::kSymmetry, "left", 'x', {}, {}, {}},
                                                   {tbc::BcKind::kPrescribed, pin.str(), {}, {}, 0.0, {}}};
  tbc::ImplicitSolver solver(lat, tbc::make_dof_map(lat, bcs));
  const auto u = solver.solve(tbc::external_forces(lat, {tbc::Load{"right", 1e6, 0.0, true}}));
  std::vector<double> fint;
  std::vector<tbc::BondForces> bf;
  tbc::internal_forces(lat, u, tbc::Kinematics::kLinear, fint, &bf);
  const tbc::ParticleStress s = tbc::zhou_stress(lat, u, bf);
  const double margin = 1e-6;
  auto band = [&](double d0, double d1) {
    std::vector<std::int32_t> ids;
    for (std::size_t p = 0; p < lat.particles(); ++p) {
      const double d = std::abs(lat.y0[p] - ymid);
      if (d >= d0 && d < d1 && lat.x0[p] > lat.x_min + margin && lat.x0[p] < lat.x_max - margin) ids.push_back(std::int32_t(p));
    }
    return ids;
  };
  const auto all = band(0, 4e-6);
  const double eps = tbc::average_strain(lat, u, all).xx;
  for (auto [d0, d1] : {std::pair{0.0, 0.15e-6}, {0.15e-6, 0.75e-6}, {0.75e-6, 1.5e-6}, {1.5e-6, 4e-6}}) {
    const auto ids = band(d0, d1);
    const double sxx = tbc::average_stress(lat, s, ids).xx, exx = tbc::average_strain(lat, u, ids).xx;
    std::printf("graded zone %.2f-%.2f um: %zu discs, sxx / (E eps_all) %.4f, eps / eps_all %.4f\n", d0 * 1e6, d1 * 1e6,
                ids.size(), sxx / (E * eps), exx / eps);
    EXPECT_GT(ids.size(), 100u);
    EXPECT_NEAR(sxx / (E * exx), 1.0, 0.08) << "band " << d0 << "-" << d1 << " m";
  }
}

}  // namespace
