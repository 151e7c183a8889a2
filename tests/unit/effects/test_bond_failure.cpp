// bond_failure against closed forms (libs/effects/bond_failure/README.md):
// - a chain of two beams pulled apart under displacement control through the time loop: the peak
//   force is the tensile strength times the weaker beam's section (within 1 %, the step of the
//   ramp there), and the work of the end force until the bond is broken is G_Ic times its section
//   (within 1 %), for two disc sizes (crack band: objective in the bond length);
// - one interface beam on a proportional mixed-mode path (prescribed ends): onset where
//   (<t_n>/N0)^2 + (t_s/S0)^2 = 1 (within the path step, 1e-3), and the work until broken equals
//   the Benzeggagh-Kenane G_c of the mode mix times the section (within 0.5 %), at B = 0, 0.5,
//   0.86 and 1; pure compression
//   never damages; Mohr-Coulomb: compression raises the shear strength by mu |sigma|;
// - a random 2D bar in tension with cracks: checkpoint and resume bit for bit, and under force
//   control (everything breaks) a clear message, no NaN;
// - scene keys checked against the schema and the data present.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <cstdlib>
#include <functional>
#include <iostream>

#include "bond_failure/bond_failure.hpp"
#include "effects_test_util.hpp"
#include "tbc/core/archive.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/materials/material_file.hpp"

namespace {
using namespace tbc;

constexpr double kE = 100e9;       // beam modulus [Pa]
constexpr double kStrength = 50e6; // [Pa]
constexpr double kGc = 5.0;        // [J/m^2]

MaterialSet one_layer() {
  MaterialSet m;
  m.add(test::constant_layer("TC", kTopCoat, kE, 0.2, 0.0));
  m.source = "test materials";
  return m;
}

std::string chain_effect() {
  return "[effects.bond_failure]\nlayers = \"TC\"\ninterfaces = \"\"\ntc_tensile_strength = 50e6\n"
         "tc_shear_strength = 50e6\ntc_g_ic = 5\ntc_g_iic = 10\n";
}

struct ChainResult {
  double peak = 0, work = 0, section = 0, last_force = 0, u_max = 0, length = 0;
  bool broken = false;
};

/// Three discs in a row (radii r, r, 1.2 r: the first beam is the thinner), the left one fixed,
/// the right one pulled by U(t) = U_max t^3 (fine steps about the peak).
ChainResult pull_chain(double r) {
  Packing pk;
  pk.x = {0, 2 * r, 4.2 * r};
  pk.y = {0, 0, 0};
  pk.radius = {r, r, 1.2 * r};
  pk.layer = {kTopCoat, kTopCoat, kTopCoat};
  pk.bond_i = {0, 1};
  pk.bond_j = {1, 2};
  pk.bond_interface = {0, 0};
  pk.boundary = {{"left", {0}}, {"right", {2}}};
  pk.domain.x_min = -r, pk.domain.x_max = 5.4 * r, pk.domain.y_min = -1.2 * r, pk.domain.y_max = 1.2 * r;
  const std::map<std::uint8_t, MicroMaterial> micro = {{kTopCoat, {kE, 0.5, 1.0}}};
  Lattice lat = build_lattice(pk, micro, 1e-6);
  const MaterialSet mats = one_layer();
  const double u_max = 1.3 * 2 * kGc / kStrength;
  const DofMap map = make_dof_map(lat, {{BcKind::kFixed, "left", {}, {}, {}, {}}, {BcKind::kPrescribed, "right", {}, u_max, 0.0, 0.0}});
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  load.factor = [](double t) { return t * t * t; };
  auto fx = parse_effects(chain_effect(), "chain.toml");
  TimeLoopOptions opt;
  for (int k = 0; k <= 3000; ++k) opt.output_times.push_back(k / 3000.0);
  ChainResult res;
  res.section = lat.bonds[0].section.A;
  res.u_max = u_max, res.length = lat.bonds[0].length0;
  double u_prev = 0, f_prev = 0;
  opt.on_output = [&](const TimeLoopFrame& f) {
    const double force = -(*f.bond_forces)[1][3];  // tension of the beam at the pulled end
    const double u = u_max * load.factor(f.time);
    res.peak = std::max(res.peak, force);
    res.work += 0.5 * (force + f_prev) * (u - u_prev);
    u_prev = u, f_prev = force;
    res.last_force = force;
  };
  run_time_loop(lat, map, mats, micro, load, TemperatureHistory::constant(25), fx, opt);
  res.broken = static_cast<const BondFailure&>(*fx[0]).damage(0) >= 1.0;
  return res;
}

TEST(BondFailure, ChainFailsAtItsStrengthAndDissipatesGcTimesItsSectionAtTwoDiscSizes) {
  for (double r : {1e-6, 0.5e-6}) {
    const ChainResult c = pull_chain(r);
    ASSERT_TRUE(c.broken) << "r = " << r;
    EXPECT_NEAR(c.peak / (kStrength * c.section), 1.0, 1e-2) << "r = " << r;
    EXPECT_NEAR(c.work / (kGc * c.section), 1.0, 1e-2) << "r = " << r;
    std::cout << "chain r = " << r << " m: peak / (s_t A) = " << c.peak / (kStrength * c.section)
              << ", work / (G_Ic A) = " << c.work / (kGc * c.section) << "\n";
    EXPECT_LT(std::abs(c.last_force), 1.01e-6 * kE * c.section * c.u_max / c.length) << "a broken beam carries only its residual stiffness";
  }
}

/// Two discs across the TGO/TC interface, ends prescribed: u_j = s (a, b, 0), u_i = 0.
struct InterfaceBond {
  Lattice lat;
  MaterialSet mats;
  std::unique_ptr<Effect> fx;
  EffectContext ctx;
  std::vector<double> u;
};

std::unique_ptr<InterfaceBond> interface_bond(const std::string& keys) {
  auto ib = std::make_unique<InterfaceBond>();
  const double r = 1e-6;
  Packing pk;
  pk.x = {0, 2 * r};
  pk.y = {0, 0};
  pk.radius = {r, r};
  pk.layer = {kOxide, kTopCoat};
  pk.bond_i = {0};
  pk.bond_j = {1};
  pk.bond_interface = {1};
  pk.domain.x_min = -r, pk.domain.x_max = 3 * r, pk.domain.y_min = -r, pk.domain.y_max = r;
  ib->lat = build_lattice(pk, {{kOxide, {kE, 0.5, 1.0}}, {kTopCoat, {kE, 0.5, 1.0}}}, 1e-6);
  ib->mats.add(test::constant_layer("TGO", kOxide, kE, 0.2, 0.0));
  ib->mats.add(test::constant_layer("TC", kTopCoat, kE, 0.2, 0.0));
  ib->mats.source = "test materials";
  ib->fx = make_effect("bond_failure", "layers = \"\"\ninterfaces = \"TGO_TC\"\n" + keys, "interface.toml");
  ib->ctx.lattice = &ib->lat;
  ib->ctx.materials = &ib->mats;
  ib->u.assign(ib->lat.dofs(), 0.0);
  ib->ctx.u = &ib->u;
  ib->fx->init(ib->ctx);
  return ib;
}

/// Walks s from 0 in steps ds until the bond breaks (or s_max); returns the first s with damage
/// and the work of the forces on the moving end.
struct PathResult {
  double onset = -1, work = 0;
  bool broken = false;
};
PathResult walk(InterfaceBond& ib, double a, double b, double ds, double s_max) {
  PathResult p;
  const auto& f = static_cast<const BondFailure&>(*ib.fx);
  double fprev[2] = {0, 0};
  for (double s = ds; s <= s_max; s += ds) {
    ib.u[3] = s * a, ib.u[4] = s * b;
    ib.fx->update_damage(ib.ctx);
    if (p.onset < 0 && f.damage(0) > 0) p.onset = s;
    const BondForces bf = beam_forces_linear(ib.lat.bonds[0], &ib.u[0], &ib.u[3]);
    // The force on the end by the beam is bf[3..4]; the work of the load that moves it is -bf . du.
    p.work += -0.5 * ((bf[3] + fprev[0]) * a + (bf[4] + fprev[1]) * b) * ds;
    fprev[0] = bf[3], fprev[1] = bf[4];
    if (f.damage(0) >= 1.0) {
      p.broken = true;
      // What the residual stiffness still holds is recovered on unloading: the rest is dissipated.
      break;
    }
  }
  return p;
}

TEST(BondFailure, MixedModeOnsetIsQuadraticAndTheEnergyIsBenzeggaghKenane) {
  const double N0 = 40e6, S0 = 60e6, GI = 2.0, GII = 6.0, eta = 1.7;
  const std::string keys = "tgo_tc_tensile_strength = 40e6\ntgo_tc_shear_strength = 60e6\ntgo_tc_g_ic = 2\ntgo_tc_g_iic = 6\n"
                           "bk_exponent = 1.7\ndamage_tolerance = 1e-6\n";
  for (const auto& [a, b] : {std::pair{1.0, 0.0}, std::pair{1.0, 4.0}, std::pair{0.1, 1.0}, std::pair{0.0, 1.0}}) {
    auto ib = interface_bond(keys);
    const BeamBond& bond = ib->lat.bonds[0];
    const double L = bond.length0, A = bond.section.A, I = bond.section.I, h = std::sqrt(12 * I / A);
    // Closed forms of the beam with both end rotations held at zero (docs/beam_model.md):
    // sigma = N / A = E a s / L, tau = V / A = 12 E I b s / (L^3 A) = E h^2 b s / L^3.
    const double tn = kE * a / L, ts = kE * h * h * b / (L * L * L);  // per unit s
    const double s0 = 1.0 / std::hypot(tn / N0, ts / S0);
    const double B = ts * ts / (tn * tn + ts * ts);
    const double Gc = GI + (GII - GI) * std::pow(B, eta);
    const double ds = s0 * 1e-3;
    const PathResult p = walk(*ib, a, b, ds, 1e4 * s0);
    ASSERT_TRUE(p.broken);
    EXPECT_GE(p.onset, s0 * (1 - 1e-12)) << "a = " << a << ", b = " << b;
    EXPECT_LE(p.onset, s0 + ds * (1 + 1e-9)) << "a = " << a << ", b = " << b;
    EXPECT_NEAR(p.work / (Gc * A), 1.0, 5e-3) << "a = " << a << ", b = " << b << ", B = " << B;
    std::cout << "interface path a = " << a << ", b = " << b << ": B = " << B << ", onset / closed form = " << p.onset / s0
              << ", work / (G_BK A) = " << p.work / (Gc * A) << "\n";
  }
}

TEST(BondFailure, PureCompressionNeverDamagesAnInterface) {
  auto ib = interface_bond("tgo_tc_tensile_strength = 40e6\ntgo_tc_shear_strength = 60e6\ntgo_tc_g_ic = 2\ntgo_tc_g_iic = 6\n");
  const PathResult p = walk(*ib, -1.0, 0.0, 1e-10, 1e-7);  // a strain of -5 %, 100 x the tensile onset
  EXPECT_LT(p.onset, 0.0);
  EXPECT_EQ(static_cast<const BondFailure&>(*ib->fx).damage(0), 0.0);
}

TEST(BondFailure, MohrCoulombShearStrengthRisesWithCompression) {
  BondStrength s;
  s.tensile = 10e6, s.shear = 20e6, s.friction = 0.5, s.G_I = 1, s.G_II = 3;
  BondLoading l;
  l.tau = 30e6;
  l.sigma = -40e6;  // strength 20 + 0.5 x 40 = 40 MPa
  BondCriterion c = bond_criterion(s, l);
  EXPECT_DOUBLE_EQ(c.lambda, 30.0 / 40.0);
  EXPECT_EQ(c.G_c, 3.0);
  l.sigma = 4e6, l.bending = 4e6, l.tau = 0;  // the fibre in tension: (4 + 4) / 10
  c = bond_criterion(s, l);
  EXPECT_DOUBLE_EQ(c.lambda, 0.8);
  EXPECT_EQ(c.G_c, 1.0);
  l.sigma = -4e6, l.bending = 0, l.tau = 0;  // pure compression
  EXPECT_EQ(bond_criterion(s, l).lambda, 0.0);
  // Linear softening: the force ratio (1 - D) kappa falls linearly from 1 at kappa = 1 to 0 at kappa_f.
  for (double k : {1.0, 2.0, 5.5, 9.0, 10.0, 12.0})
    EXPECT_NEAR((1 - softening_damage(k, 10.0)) * k, std::max(0.0, (10.0 - k) / 9.0), 1e-12) << k;
}

/// A random bar of one layer (TC), symmetric on the left and bottom, pulled on the right.
struct BarRun {
  std::vector<std::vector<double>> u, damage;
  double broken_area = 0;  ///< sum of the sections of the broken bonds at the end [m^2]
  TimeLoopReport report;
};
BarRun pull_bar(const std::function<void(TimeLoopOptions&)>& configure = {}, bool force_control = false,
               int particles = 300, double* work = nullptr) {
  Packing pk = test::rectangle_packing(16e-6, 8e-6, particles, 5);
  for (auto& l : pk.layer) l = kTopCoat;
  const std::map<std::uint8_t, MicroMaterial> micro = {{kTopCoat, {kE, 0.5, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  const MaterialSet mats = one_layer();
  std::vector<BoundaryCondition> bcs = {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  if (force_control) {
    load.f_unit = external_forces(lat, {{"right", 400e6, 0, true, false}});  // a traction [Pa]
  } else {
    bcs.push_back({BcKind::kPrescribed, "right", {}, 0.2e-6, {}, {}});
  }
  const DofMap map = make_dof_map(lat, bcs);
  auto fx = parse_effects("[effects.bond_failure]\nlayers = \"TC\"\ninterfaces = \"\"\ntc_tensile_strength = 150e6\n"
                          "tc_shear_strength = 150e6\ntc_g_ic = 2\ntc_g_iic = 4\nmax_breaks_per_increment = 1\n",
                          "bar.toml");
  TimeLoopOptions opt;
  for (int k = 0; k <= 20; ++k) opt.output_times.push_back(k / 20.0);
  load.factor = [](double t) { return t; };
  BarRun r;
  opt.on_output = [&](const TimeLoopFrame& f) {
    r.u.push_back(*f.u);
    std::map<std::string, std::vector<double>> bf;
    add_effect_bond_fields(f, bf);
    r.damage.push_back(bf.at("bond_damage"));
  };
  if (configure) configure(opt);
  // The work of the reaction on the right side, summed over every increment (the checkpoint
  // callback sees each one's equilibrium and damaged sections).
  double u_prev = 0, f_prev = 0;
  if (work) {
    *work = 0;
    opt.max_increment = 4e-3;
    opt.checkpoint_due = [](std::size_t) { return true; };
    opt.on_checkpoint = [&, lat](Archive& a) mutable {
      const auto& E = a.reals("lattice/section_E");
      for (std::size_t k = 0; k < lat.bonds.size(); ++k) lat.bonds[k].section.E = E[k];
      std::vector<double> f;
      internal_forces(lat, a.reals("equilibrium/u"), Kinematics::kLinear, f);
      double reaction = 0;
      for (auto p : lat.sets.at("right")) reaction -= f[3 * std::size_t(p)];
      const double u = 0.2e-6 * a.reals("loop/state")[0];
      *work += 0.5 * (reaction + f_prev) * (u - u_prev);
      if (std::getenv("TBC_BAR_TRACE")) std::cout << "trace " << u << " " << reaction << " " << *work << "\n";
      u_prev = u, f_prev = reaction;
    };
  }
  r.report = run_time_loop(lat, map, mats, micro, load, TemperatureHistory::constant(25), fx, opt);
  const auto& bf = static_cast<const BondFailure&>(*fx[0]);
  for (std::size_t k = 0; k < lat.bonds.size(); ++k)
    if (bf.damage(k) >= 1.0) r.broken_area += lat.bonds[k].section.A;
  return r;
}

TEST(BondFailure, EnergyToPullARandomBarApartIsGcTimesTheBrokenSectionsAtTwoDiscSizes) {
  // The work of the pulling force until the bar is apart (u = 0.2 um, the force then near zero)
  // against G_Ic times the crack area the broken bonds carried (their sections h t), at 300 and
  // 1200 discs in the same bar: the crack band makes each bond dissipate G_c A, so the ratio is 1
  // up to the damage of the bonds left unbroken beside the crack and the energy released in the
  // unstable jumps (within 10 % at both sizes). The work per ligament area W / (H t) is stated.
  double w[2], ratio[2];
  for (int q = 0; q < 2; ++q) {
    const BarRun r = pull_bar({}, false, q == 0 ? 300 : 1200, &w[q]);
    std::size_t broken = 0;
    for (double d : r.damage.back()) broken += d >= 1.0;
    ratio[q] = w[q] / (2.0 * r.broken_area);
    std::cout << (q == 0 ? 300 : 1200) << " discs: W / (G_Ic sum A_broken) = " << ratio[q] << ", W / (H t) = "
              << w[q] / 8e-6 << " J/m^2 = " << w[q] / 8e-6 / 2.0 << " G_Ic; " << broken << " bonds broken, "
              << r.report.steps << " increments\n";
    EXPECT_GE(ratio[q], 1.0 - 1e-3) << "every broken bond dissipates at least G_c A";
    EXPECT_LE(ratio[q], 1.10);
  }
}

TEST(BondFailure, BilayerPulledAcrossAWeakInterfaceDebondsAlongIt) {
  // BC below, TC above a flat interface (random packing), the top pulled up, the bottom on
  // symmetry: with layers 20 x stronger than the interface, every broken bond crosses the
  // interface, at least 90 % of the interface bonds break, and the pulling force falls below 1 %
  // of its peak (the layers are apart).
  const Packing pk = test::rectangle_packing(12e-6, 12e-6, 400, 3, 6e-6);
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {kE, 0.5, 1.0}}, {kTopCoat, {kE, 0.5, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  MaterialSet mats;
  mats.add(test::constant_layer("BC", kBondCoat, kE, 0.2, 0.0));
  mats.add(test::constant_layer("TC", kTopCoat, kE, 0.2, 0.0));
  mats.source = "test materials";
  const DofMap map = make_dof_map(lat, {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "bottom", {}, {}, {}, {}},
                                        {BcKind::kPrescribed, "top", {}, {}, 0.1e-6, {}}});
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  load.factor = [](double t) { return t; };
  auto fx = parse_effects("[effects.bond_failure]\nlayers = \"BC,TC\"\ninterfaces = \"BC_TC\"\n"
                          "bc_tensile_strength = 1e9\nbc_shear_strength = 1e9\nbc_g_ic = 40\nbc_g_iic = 40\n"
                          "tc_tensile_strength = 1e9\ntc_shear_strength = 1e9\ntc_g_ic = 40\ntc_g_iic = 40\n"
                          "bc_tc_tensile_strength = 50e6\nbc_tc_shear_strength = 50e6\nbc_tc_g_ic = 1\nbc_tc_g_iic = 2\n",
                          "bilayer.toml");
  TimeLoopOptions opt;
  for (int k = 0; k <= 40; ++k) opt.output_times.push_back(k / 40.0);
  double peak = 0, last = 0;
  opt.on_output = [&](const TimeLoopFrame& f) {
    double reaction = 0;  // on the top set, from the bonds' end forces
    std::vector<std::uint8_t> top(lat.particles(), 0);
    for (auto p : lat.sets.at("top")) top[std::size_t(p)] = 1;
    for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
      if (top[std::size_t(lat.bonds[k].i)]) reaction -= (*f.bond_forces)[k][1];
      if (lat.bonds[k].mirror < 0 && top[std::size_t(lat.bonds[k].j)]) reaction -= (*f.bond_forces)[k][4];
    }
    peak = std::max(peak, reaction);
    last = reaction;
  };
  run_time_loop(lat, map, mats, micro, load, TemperatureHistory::constant(25), fx, opt);
  const auto& bf = static_cast<const BondFailure&>(*fx[0]);
  std::size_t interface = 0, broken_interface = 0, broken_layers = 0;
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    const bool across = lat.layer[std::size_t(lat.bonds[k].i)] != lat.layer[std::size_t(lat.bonds[k].j)];
    interface += across;
    if (bf.damage(k) >= 1.0) (across ? broken_interface : broken_layers) += 1;
  }
  std::cout << "bilayer: " << broken_interface << " of " << interface << " interface bonds broken, " << broken_layers
            << " layer bonds; force peak " << peak << " N, last " << last << " N\n";
  ASSERT_GT(interface, 10u);
  EXPECT_EQ(broken_layers, 0u);
  EXPECT_GE(double(broken_interface), 0.9 * double(interface));
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(std::abs(last), 0.01 * peak);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(BondFailure, CrackedBarResumesBitForBit) {
  std::vector<Archive> saved;
  const BarRun ref = pull_bar([&](TimeLoopOptions& o) {
    o.checkpoint_due = [](std::size_t) { return true; };
    o.on_checkpoint = [&](Archive& a) { saved.push_back(a); };
  });
  std::size_t broken = 0, damaged = 0;
  for (double d : ref.damage.back()) broken += d >= 1.0, damaged += d > 0;
  ASSERT_GT(broken, 5u) << "the bar should crack";
  EXPECT_GT(ref.report.rejected, 0u) << "the bound of 1 break per increment should have shortened increments";
  const BarRun plain = pull_bar();
  ASSERT_EQ(plain.u.size(), ref.u.size());
  EXPECT_TRUE(same_bits(plain.u.back(), ref.u.back())) << "checkpointing changes nothing";
  ASSERT_GT(saved.size(), 4u);
  for (std::size_t c : {saved.size() / 3, saved.size() / 2, saved.size() - 2}) {
    std::size_t frames_before = 0;
    const BarRun res = pull_bar([&](TimeLoopOptions& o) { o.resume = &saved[c]; });
    frames_before = ref.u.size() - res.u.size();
    ASSERT_LT(frames_before, ref.u.size());
    for (std::size_t k = 0; k < res.u.size(); ++k) {
      EXPECT_TRUE(same_bits(res.u[k], ref.u[frames_before + k])) << "checkpoint " << c << ", frame " << k;
      EXPECT_TRUE(same_bits(res.damage[k], ref.damage[frames_before + k])) << "checkpoint " << c << ", frame " << k;
    }
  }
  {  // A checkpoint of the layout before the effect kept its own moduli (context/bond_undamaged_E,
     // context/bond_stiffness_factor) resumes to the same bits.
    const Archive& now = saved[saved.size() / 2];
    Archive old;
    std::size_t moved = 0;
    for (const auto& [k, v] : now.all_reals()) {
      if (k.size() > 12 && k.compare(k.size() - 12, 12, "/undamaged_E") == 0) {
        old.put("context/bond_undamaged_E", v);
        ++moved;
      } else {
        old.put(k, v);
      }
    }
    for (const auto& [k, v] : now.all_ints()) old.put_ints(k, v);
    for (const auto& [k, v] : now.all_texts()) old.put_text(k, v);
    ASSERT_EQ(moved, 1u);
    old.put("context/bond_stiffness_factor", std::vector<double>(old.reals("context/bond_undamaged_E").size(), 1.0));  // ignored
    const BarRun res = pull_bar([&](TimeLoopOptions& o) { o.resume = &old; });
    const std::size_t frames_before = ref.u.size() - res.u.size();
    for (std::size_t k = 0; k < res.u.size(); ++k) EXPECT_TRUE(same_bits(res.u[k], ref.u[frames_before + k])) << "old layout, frame " << k;
  }
  std::cout << "bar: " << broken << " broken, " << damaged << " damaged of " << ref.damage.back().size() << " bonds; "
            << ref.report.steps << " increments, " << ref.report.rejected << " taken again shorter\n";
}

TEST(BondFailure, BarUnderForceBeyondItsStrengthStopsWithAMessage) {
  try {
    pull_bar({}, true);
    FAIL() << "a traction beyond the strength should break the bar";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(m.find("the structure has failed") != std::string::npos || m.find("grows unstably") != std::string::npos) << m;
    EXPECT_EQ(m.find("non-finite"), std::string::npos) << m;
    std::cout << m << "\n";
  }
}

TEST(BondFailure, DynamicRelaxationRouteIsRefused) {
  try {
    pull_bar([](TimeLoopOptions& o) { o.equilibrium = EquilibriumRoute::kDynamicRelaxation; });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs the implicit route"), std::string::npos) << e.what();
  }
}

TEST(BondFailure, SceneKeysAreChecked) {
  EXPECT_THROW(parse_effects("[effects.bond_failure]\nfriction_coefficient = -1\n", "s.toml"), InputError);
  EXPECT_THROW(parse_effects("[effects.bond_failure]\ntc_tensil_strength = 1\n", "s.toml"), InputError);
  // The BC layer has no fracture data in the materials file: the message names what is missing.
  const MaterialSet mats = read_material_set(std::string(TBC_SOURCE_DIR) + "/data/materials/tbc_paper.toml");
  Lattice lat;
  EffectContext ctx;
  ctx.lattice = &lat;
  ctx.materials = &mats;
  auto fx = make_effect("bond_failure", "layers = \"BC\"", "s.toml");
  try {
    fx->init(ctx);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tensile_strength of BC"), std::string::npos) << e.what();
  }
  fx = make_effect("bond_failure", "layers = \"YSZ\"", "s.toml");
  EXPECT_THROW(fx->init(ctx), InputError);
  fx = make_effect("bond_failure", "interfaces = \"TC_TGO\"", "s.toml");
  EXPECT_THROW(fx->init(ctx), InputError);
  // Mohr-Coulomb with its tension cut-off needs c - mu s_t > 0.
  fx = make_effect("bond_failure", "layers = \"TC\"\ninterfaces = \"\"\ntc_shear_strength = 1e6\ntc_tensile_strength = 3e6", "s.toml");
  try {
    fx->init(ctx);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be > 0 at the tensile strength"), std::string::npos) << e.what();
  }
  // The default (TC, TGO, BC_TGO, TGO_TC) finds all its data in the materials file.
  fx = make_effect("bond_failure", "", "s.toml");
  EXPECT_NO_THROW(fx->init(ctx));
}

}  // namespace
