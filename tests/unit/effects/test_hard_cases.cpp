// Hard cases (issue 8): each ends with finite, bounded results or a clear error, never NaN.
// Small lattices and short histories (CI); the bounds are physical ones stated per case.
#include <gtest/gtest.h>

#include <cmath>

#include "effects_test_util.hpp"
#include "norton_creep/norton_creep.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/solver/explicit.hpp"
#include "tbc/solver/implicit.hpp"
#include "tgo_growth/tgo_growth.hpp"
#include <opencv2/core.hpp>
#include "tbc/image/label_mask.hpp"

namespace {
using namespace tbc;

/// Largest |component| of a stress field; NaN propagates (then every bound test fails).
double max_abs(const ParticleStress& s) {
  double m = 0;
  for (std::size_t p = 0; p < s.xx.size(); ++p) {
    if (!std::isfinite(s.xx[p] + s.yy[p] + s.xy[p])) return std::numeric_limits<double>::quiet_NaN();
    m = std::max({m, std::abs(s.xx[p]), std::abs(s.yy[p]), std::abs(s.xy[p])});
  }
  return m;
}

/// A BC/TC bilayer (split at half height) heated from 25 degC, with the given moduli and effects.
struct Bilayer {
  Packing pk;
  Lattice lat;
  MaterialSet mats;
  std::map<std::uint8_t, MicroMaterial> micro;
  Bilayer(double E_bc, double E_tc, double B = 0, double n = 1, int particles = 600) {
    pk = test::rectangle_packing(6e-6, 6e-6, particles, 4, 3e-6);
    const double ratio = test::micro_ratio(pk, 0.5);
    micro = {{kBondCoat, {E_bc * ratio, 0.5, 1.0}}, {kTopCoat, {E_tc * ratio, 0.5, 1.0}}};
    lat = build_lattice(pk, micro);
    mats.add(test::constant_layer("BC", 1, E_bc, 0.3, 16e-6, B, n));
    mats.add(test::constant_layer("TC", 3, E_tc, 0.2, 10e-6, B, n));
  }
  std::vector<BoundaryCondition> bcs() const {
    return {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  }
};

struct RunResult {
  double smax = 0;  ///< largest |stress| over all outputs
  TimeLoopReport report;
};

RunResult run(Bilayer& b, const std::string& effects, const TemperatureHistory& T, std::vector<double> times,
              double max_increment = std::numeric_limits<double>::infinity(), double tolerance = 1e-3) {
  const DofMap map = make_dof_map(b.lat, b.bcs());
  MechanicalLoad load;
  load.f_unit.assign(b.lat.dofs(), 0.0);
  auto fx = parse_effects(effects, "hard.toml");
  TimeLoopOptions opt;
  opt.output_times = std::move(times);
  opt.max_increment = max_increment;
  opt.tolerance = tolerance;
  RunResult r;
  opt.on_output = [&](const TimeLoopFrame& f) { r.smax = std::max(r.smax, max_abs(*f.stress)); };
  r.report = run_time_loop(b.lat, map, b.mats, b.micro, load, T, fx, opt);
  return r;
}

/// A BC/TGO/TC lattice of a packing with constant layer properties, held by symmetry at the left
/// and the bottom; heat() runs the effects named from 25 to 1100 degC in 300 s (then held) and
/// returns the largest |stress| at the last output time.
struct Layered {
  Lattice lat;
  MaterialSet mats;
  std::map<std::uint8_t, MicroMaterial> micro;
  std::vector<std::unique_ptr<Effect>> fx;
  explicit Layered(const Packing& pk) {
    const double ratio = test::micro_ratio(pk, 0.5);
    micro = {{kBondCoat, {183e9 * ratio, 0.5, 1.0}}, {kOxide, {380e9 * ratio, 0.5, 1.0}}, {kTopCoat, {17.5e9 * ratio, 0.5, 1.0}}};
    lat = build_lattice(pk, micro);
    mats.add(test::constant_layer("BC", 1, 183e9, 0.3, 16e-6));
    mats.add(test::constant_layer("TGO", 2, 380e9, 0.27, 8e-6));
    mats.add(test::constant_layer("TC", 3, 17.5e9, 0.2, 10e-6));
  }
  double heat(const std::string& effects, std::vector<double> times) {
    const DofMap map = make_dof_map(lat, {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}});
    MechanicalLoad load;
    load.f_unit.assign(lat.dofs(), 0.0);
    fx = parse_effects(effects, "hard.toml");
    TimeLoopOptions to;
    to.output_times = std::move(times);
    double smax = 0;
    to.on_output = [&](const TimeLoopFrame& f) { smax = max_abs(*f.stress); };
    run_time_loop(lat, map, mats, micro, load, TemperatureHistory::table({0, 300}, {25, 1100}), fx, to);
    return smax;
  }
};

TEST(HardCases, StiffnessContrastOfAThousandAcrossAnInterface) {
  // 200 GPa below 0.2 GPa, mismatch strain 6e-6 x 1075: the stress is bounded by the stiff
  // layer's fully constrained thermal stress E alpha dT / (1 - nu), with a factor 3 for the
  // interface corners.
  Bilayer b(200e9, 0.2e9);
  const auto r = run(b, "[effects.thermal_expansion]\n", TemperatureHistory::table({0, 300}, {25, 1100}), {300});
  const double bound = 3 * 200e9 * 16e-6 * 1075 / 0.7;
  EXPECT_TRUE(std::isfinite(r.smax));
  EXPECT_GT(r.smax, 0.0);
  EXPECT_LT(r.smax, bound);
}

TEST(HardCases, ReferenceMaterialsAtRoomTemperatureAndAtDwell) {
  // The paper's tables, elastic and thermal, at 25 degC (no load: exactly zero) and at 1100 degC.
  for (double T : {25.0, 1100.0}) {
    Bilayer b(183e9, 17.5e9);
    const auto r = run(b, "[effects.thermal_expansion]\n[effects.temperature_dependent_elasticity]\n",
                       TemperatureHistory::table({0, 300}, {25, T}), {300});
    if (T == 25.0) EXPECT_EQ(r.smax, 0.0);
    else EXPECT_TRUE(std::isfinite(r.smax) && r.smax > 0 && r.smax < 3 * 183e9 * 16e-6 * 1075 / 0.7);
  }
}

TEST(HardCases, TemperatureBeyondTheTablesIsHeldAndStaysFinite) {
  // 1500 degC: every table is held at its end value (a warning); the result is finite and bounded.
  Bilayer b(183e9, 17.5e9);
  const auto r = run(b, "[effects.thermal_expansion]\n[effects.temperature_dependent_elasticity]\n",
                     TemperatureHistory::table({0, 300}, {25, 1500}), {300});
  EXPECT_TRUE(std::isfinite(r.smax));
  EXPECT_LT(r.smax, 3 * 183e9 * 16e-6 * 1475 / 0.7);
}

TEST(HardCases, HeatingAHundredTimesFasterWithCreep) {
  // 25 -> 1100 degC in 3 s (paper: 300 s) with Norton creep above 700 degC, then 60 s of dwell:
  // creep steps are cut at 25 degC of the ramp; stress stays below the elastic bound.
  Bilayer b(183e9, 17.5e9, 1e-16, 1);
  const auto r = run(b, "[effects.thermal_expansion]\n[effects.norton_creep]\n",
                     TemperatureHistory::table({0, 3, 63}, {25, 1100, 1100}), {3, 63});
  EXPECT_TRUE(std::isfinite(r.smax));
  EXPECT_LT(r.smax, 3 * 183e9 * 16e-6 * 1075 / 0.7);
  EXPECT_GE(r.report.steps, 1075u / 25u * 3u / 5u);  // the ramp above 700 degC alone needs 16 steps
}

TEST(HardCases, UnloadedAndStressFreeCreepStaysZero) {
  // No load, no thermal expansion: every stress is zero, sigma_e = 0 everywhere; creep must not
  // produce NaN (0^(n-1)) nor any strain, also for n = 5.
  for (double n : {1.0, 5.0}) {
    Bilayer b(183e9, 17.5e9, 1e-16, n);
    const DofMap map = make_dof_map(b.lat, b.bcs());
    MechanicalLoad load;
    load.f_unit.assign(b.lat.dofs(), 0.0);
    auto fx = parse_effects("[effects.norton_creep]\n", "hard.toml");
    TimeLoopOptions opt;
    opt.output_times = {36000};
    double smax = -1, emax = -1;
    opt.on_output = [&](const TimeLoopFrame& f) {
      smax = max_abs(*f.stress);
      const auto* c = dynamic_cast<const NortonCreep*>((*f.effects)[0].get());
      emax = 0;
      for (std::size_t p = 0; p < b.lat.particles(); ++p)
        for (double e : c->strain(p)) emax = std::max(emax, std::abs(e));
    };
    run_time_loop(b.lat, map, b.mats, b.micro, load, TemperatureHistory::constant(1100), fx, opt);
    EXPECT_EQ(smax, 0.0);
    EXPECT_EQ(emax, 0.0);
  }
}

// The same for the plain rate law and the halo-smoothed one (stress_smoothing = "halo": its
// operator S dg S is self-adjoint and positive semi-definite, so the same stability bounds hold).
void norton_five_in_one_ten_or_a_thousand_steps(const std::string& creep_table) {
  // n = 5 and B such that the bilayer's initial mismatch stress (about 64 MPa) would give 20 %
  // creep strain in 10 h if held (B sigma^5 t = 0.2): the 10 h dwell asked for in 1, 10 and 1000
  // fixed steps (error control off). A step beyond the 64-stage stability reach of the
  // Runge-Kutta-Chebyshev method is split (reported); every run is finite, relaxes the stress,
  // and its final stress approaches the error-controlled reference as the steps grow.
  const double B = 0.2 / (36000 * std::pow(64e6, 5));
  SCOPED_TRACE(creep_table);
  auto final_stress = [&](int steps, double tolerance) {
    Bilayer b(183e9, 17.5e9, B, 5);
    const DofMap map = make_dof_map(b.lat, b.bcs());
    MechanicalLoad load;
    load.f_unit.assign(b.lat.dofs(), 0.0);
    auto fx = parse_effects("[effects.thermal_expansion]\n" + creep_table, "hard.toml");
    TimeLoopOptions opt;
    opt.output_times = {1, 36001};
    if (steps > 0) opt.max_increment = 36000.0 / steps;
    opt.tolerance = tolerance;
    std::vector<double> smax;
    opt.on_output = [&](const TimeLoopFrame& f) { smax.push_back(max_abs(*f.stress)); };
    const auto rep = run_time_loop(b.lat, map, b.mats, b.micro, load, TemperatureHistory::constant(1100), fx, opt);
    std::printf("n = 5, %d steps asked: %zu increments, %zu stages, stress %.4g -> %.4g MPa\n", steps, rep.steps,
                rep.stages, smax[0] / 1e6, smax[1] / 1e6);
    EXPECT_TRUE(std::isfinite(smax[1]));
    EXPECT_LT(smax[1], smax[0]);
    return smax[1];
  };
  const double ref = final_stress(0, 1e-5);
  double prev = std::numeric_limits<double>::infinity();
  for (int steps : {1, 10, 1000}) {
    const double err = std::abs(final_stress(steps, 1e30) - ref) / ref;
    std::printf("  error against the reference %.3g\n", err);
    EXPECT_LE(err, prev * (1 + 1e-6) + 1e-9);
    prev = err;
  }
}

TEST(HardCases, NortonFiveToTwentyPercentInOneTenOrAThousandSteps) {
  norton_five_in_one_ten_or_a_thousand_steps("[effects.norton_creep]\n");
}

TEST(HardCases, NortonFiveToTwentyPercentInOneTenOrAThousandStepsWithTheHalo) {
  norton_five_in_one_ten_or_a_thousand_steps("[effects.norton_creep]\nstress_smoothing = \"halo\"\n");
}

TEST(HardCases, ThousandHourDwellTurnsTheWholeTopCoatIntoOxide) {
  // h(1000 h) = 0.3646 um sqrt(1000) = 11.5 um > the 3 um top coat: every TC particle converts,
  // and the run stays finite.
  PackOptions opt;
  opt.rcp.particles = 500;
  opt.rcp.seed = 3;
  const Packing pk = make_packing(*make_layered_domain(6e-6, 6e-6, {InterfaceCurve{2e-6, 0, 6e-6, 0}, InterfaceCurve{3e-6, 0, 6e-6, 0}},
                                                       {kBondCoat, kOxide, kTopCoat}),
                                  opt);
  Layered c(pk);
  const std::size_t tc0 = std::size_t(std::count(c.lat.layer.begin(), c.lat.layer.end(), kTopCoat));
  const double smax = c.heat("[effects.thermal_expansion]\n[effects.tgo_growth]\n", {300, 3.6e6 + 300});
  EXPECT_GT(tc0, 0u);
  EXPECT_EQ(std::count(c.lat.layer.begin(), c.lat.layer.end(), kTopCoat), 0);
  EXPECT_EQ(dynamic_cast<const TgoGrowth*>(c.fx[1].get())->converted(), tc0);
  EXPECT_TRUE(std::isfinite(smax));
}

TEST(HardCases, ExplicitAtNineTenthsOfTheCriticalStepStaysBounded) {
  // Undamped velocity Verlet at 0.9 of the critical step for 1e5 steps under a sudden load: the
  // total energy stays below 1 % of the static work (an unstable step grows it without bound).
  Bilayer b(183e9, 17.5e9, 0, 1, 150);
  const std::vector<BoundaryCondition> bcs = {{BcKind::kFixed, "bottom", {}, {}, {}, {}}};
  const auto f = external_forces(b.lat, {{"top", 1e6, 2e6, true}});
  ImplicitSolver imp(b.lat, make_dof_map(b.lat, bcs));
  const auto us = imp.solve(f);
  double work = 0;
  for (std::size_t d = 0; d < us.size(); ++d) work += f[d] * us[d];
  ExplicitOptions o;
  o.damping = false;
  o.safety = 0.9;
  o.kinematics = Kinematics::kLinear;
  ExplicitSolver ex(b.lat, make_dof_map(b.lat, bcs), o);
  double emax = 0;
  for (int k = 0; k < 100; ++k) {
    ex.step(f, 1.0, 1000);
    emax = std::max(emax, std::abs(ex.total_energy(f)));
  }
  EXPECT_TRUE(std::isfinite(emax));
  EXPECT_LT(emax, 0.01 * work);
}

TEST(HardCases, ExplicitStepBeyondTheCriticalIsRefused) {
  Bilayer b(183e9, 17.5e9, 0, 1, 150);
  ExplicitOptions o;
  o.safety = 1.2;
  try {
    ExplicitSolver ex(b.lat, make_dof_map(b.lat, {{BcKind::kFixed, "bottom", {}, {}, {}, {}}}), o);
    FAIL() << "a step of 1.2 x the critical one must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("critical"), std::string::npos) << e.what();
  }
}

TEST(HardCases, RadiusRatioOfTenBetweenNeighbours) {
  // One disc of radius 10 r bonded to a ring of discs of radius r, the ring chained: tension on
  // the right, the left held. Finite, and the big disc carries the load (bounded stresses).
  Packing p;
  const double r = 1e-7, R = 10 * r;
  p.x.push_back(0), p.y.push_back(0), p.radius.push_back(R), p.layer.push_back(kBondCoat);
  const int ring = 40;
  for (int k = 0; k < ring; ++k) {
    const double a = 2 * M_PI * k / ring;
    p.x.push_back((R + r) * std::cos(a)), p.y.push_back((R + r) * std::sin(a)), p.radius.push_back(r), p.layer.push_back(kBondCoat);
    p.bond_i.push_back(0), p.bond_j.push_back(k + 1);
    p.bond_i.push_back(k + 1), p.bond_j.push_back(k + 1 < ring ? k + 2 : 1);
  }
  p.bond_interface.assign(p.bond_i.size(), 0);
  p.boundary["left"] = {1 + ring / 2};
  p.boundary["right"] = {1};
  p.boundary["bottom"] = {};
  p.boundary["top"] = {};
  p.domain.x_min = -R - 2 * r, p.domain.x_max = R + 2 * r, p.domain.y_min = -R - 2 * r, p.domain.y_max = R + 2 * r;
  p.quality.packing_fraction = 0.85;
  for (std::size_t b = 0; b < p.bonds(); ++b)
    if (p.bond_i[b] > p.bond_j[b]) std::swap(p.bond_i[b], p.bond_j[b]);
  const Lattice lat = build_lattice(p, {{kBondCoat, {1e11, 0.5, 1.0}}});
  ImplicitSolver solver(lat, make_dof_map(lat, {{BcKind::kFixed, "left", {}, {}, {}, {}}}));
  const auto u = solver.solve(external_forces(lat, {{"right", 1e-3, 0.0, false}}));
  std::vector<BondForces> bf;
  std::vector<double> f;
  internal_forces(lat, u, Kinematics::kLinear, f, &bf);
  const auto s = zhou_stress(lat, u, bf);
  EXPECT_TRUE(std::isfinite(max_abs(s)));
  EXPECT_GT(u[3 * 1], 0.0);  // the loaded disc moves with the load
}

TEST(HardCases, AnOxideLayerOneParticleThick) {
  // A TGO band of about one mean diameter between BC and TC, heated to 1100 degC with all the
  // elastic-thermal effects: finite and bounded.
  PackOptions opt;
  opt.rcp.particles = 800;
  opt.rcp.seed = 9;
  const Packing pk = make_packing(*make_layered_domain(6e-6, 6e-6, {InterfaceCurve{3e-6, 0, 6e-6, 0}, InterfaceCurve{3.2e-6, 0, 6e-6, 0}},
                                                       {kBondCoat, kOxide, kTopCoat}),
                                  opt);
  const auto tgo = std::count(pk.layer.begin(), pk.layer.end(), kOxide);
  ASSERT_GT(tgo, 0);
  const double smax = Layered(pk).heat("[effects.thermal_expansion]\n", {300});
  EXPECT_TRUE(std::isfinite(smax));
  EXPECT_LT(smax, 3 * 380e9 * 16e-6 * 1075 / 0.7);
}

TEST(HardCases, AMaskWithThinPores) {
  // A 120 x 120 px BC/TC mask (50 nm pixels) with pores of one and two pixels width across the top
  // coat (thinner than a disc): pack drops the discs on pores and bonds the rest; heating to
  // 1100 degC stays finite and bounded.
  LabelMask mask;
  mask.pixel_size = 5e-8;
  mask.source = "thin_pores (in memory)";
  mask.labels = cv::Mat(120, 120, CV_8UC1, cv::Scalar(kTopCoat));
  mask.labels.rowRange(60, 120).setTo(cv::Scalar(kBondCoat));  // row 0 is the top of the image
  for (int c = 10; c < 110; ++c) mask.labels.at<std::uint8_t>(20, c) = kPore;  // 1 px wide
  for (int r = 5; r < 55; ++r) mask.labels.at<std::uint8_t>(r, 70) = mask.labels.at<std::uint8_t>(r, 71) = kPore;
  PackOptions opt;
  opt.rcp.particles = 700;
  opt.rcp.seed = 2;
  const Packing pk = make_packing(*make_mask_domain(mask), opt);
  ASSERT_GT(pk.particles(), 300u);
  const double smax = Layered(pk).heat("[effects.thermal_expansion]\n", {300});
  EXPECT_TRUE(std::isfinite(smax));
  EXPECT_GT(smax, 0.0);
  EXPECT_LT(smax, 3 * 183e9 * 16e-6 * 1075 / 0.7);
}

}  // namespace
