// The generic effect test (house style 9): one TOML per effect, libs/effects/<name>/effect_case.toml
// or tests/effects/<name>.toml, each a two-bond
// scene (three discs in a row, particle 0 clamped, an axial force on particle 2) with the expected
// chain strain, stored energy (sum N^2 L / (2 E A)) and, where given, the number of discs whose layer
// the effect changed (tgo_growth), each with its tolerance. Every registered effect must have a file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <toml++/toml.h>

#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"

namespace {
using namespace tbc;
namespace fs = std::filesystem;

/// The case of effect `name`: in its own folder when it has one there, else in tests/effects/.
fs::path case_file(const std::string& name) {
  const fs::path own = fs::path(TBC_SOURCE_DIR) / "libs" / "effects" / name / "effect_case.toml";
  return fs::exists(own) ? own : fs::path(TBC_SOURCE_DIR) / "tests" / "effects" / (name + ".toml");
}

class EffectCase : public ::testing::TestWithParam<std::string> {};

TEST_P(EffectCase, TwoBondSceneMatchesExpectation) {
  const toml::table t = toml::parse_file(case_file(GetParam()).string());
  const auto& sc = *t["scene"].as_table();
  const auto& ex = *t["expect"].as_table();
  const double r = sc["radius"].value<double>().value(), E = sc["E"].value<double>().value();
  const double E_hot = sc["E_hot"].value<double>().value(), alpha = sc["alpha"].value<double>().value();
  const double F = sc["force"].value<double>().value();
  Packing p;
  const auto* layers = sc["layers"].as_array();
  for (int k = 0; k < 3; ++k) {
    p.x.push_back(2 * r * k);
    p.y.push_back(0);
    p.radius.push_back(r);
    p.layer.push_back(std::uint8_t(layers->get(std::size_t(k))->value<int>().value()));
  }
  p.bond_i = {0, 1};
  p.bond_j = {1, 2};
  p.bond_interface = {0, 0};
  p.boundary = {{"left", {0}}, {"right", {2}}, {"bottom", {}}, {"top", {}}};
  p.quality.packing_fraction = 0.85;
  p.domain.x_min = -r;
  p.domain.x_max = 5 * r;
  p.domain.y_min = -r;
  p.domain.y_max = r;
  std::map<std::uint8_t, MicroMaterial> micro;
  MaterialSet mats;
  const double B = sc["B"].value_or(0.0), n = sc["n"].value_or(1.0);
  const char* names[4] = {"", "BC", "TGO", "TC"};
  for (std::uint8_t l : {kBondCoat, kOxide, kTopCoat}) {
    micro[l] = {E, 0.5, 1.0};
    mats.add(MaterialTable(names[l], l, PiecewiseLinear({25, 1100}, {E, E_hot}), PiecewiseLinear(0.3),
                           PiecewiseLinear(alpha), B > 0 ? PiecewiseLinear(B) : PiecewiseLinear(),
                           B > 0 ? PiecewiseLinear(n) : PiecewiseLinear(), 700));
  }
  Lattice lat = build_lattice(p, micro);
  const DofMap map = make_dof_map(lat, {{BcKind::kFixed, "left", {}, {}, {}, {}}});
  MechanicalLoad load;
  load.f_unit = external_forces(lat, {{"right", F, 0, false}});
  std::vector<std::unique_ptr<Effect>> fx;
  fx.push_back(make_effect(t["effect"].value<std::string>().value(), t["table"].value_or(std::string())));
  const auto* T = sc["temperature"].as_array();
  const double t_end = sc["t_end"].value<double>().value();
  TimeLoopOptions opt;
  const int outputs = sc["outputs"].value<int>().value();
  for (int k = 1; k <= outputs; ++k) opt.output_times.push_back(t_end * k / outputs);
  std::vector<double> u;
  std::vector<BondForces> bf;
  opt.on_output = [&](const TimeLoopFrame& f) {
    u = *f.u;
    bf = *f.bond_forces;
  };
  run_time_loop(lat, map, mats, micro, load,
                TemperatureHistory::table({0, t_end}, {T->get(0)->value<double>().value(), T->get(1)->value<double>().value()}),
                fx, opt);
  const double strain = (u[6] - u[0]) / (4 * r);
  const double want = ex["strain"].value<double>().value(), tol = ex["tolerance"].value<double>().value();
  EXPECT_NEAR(strain, want, want != 0 ? tol * std::abs(want) : tol) << GetParam();
  double energy = 0;
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    const BeamBond& b = lat.bonds[k];
    const double N = std::hypot(bf[k][3], bf[k][4]);
    energy += N * N * b.length0 / (2 * b.section.E * b.section.A);
  }
  EXPECT_NEAR(energy, ex["energy"].value<double>().value(), ex["energy_tolerance"].value<double>().value()) << GetParam();
  if (auto c = ex["converted"].value<int>()) {  // particles whose layer the effect changed
    int changed = 0;
    for (std::size_t k = 0; k < p.layer.size(); ++k) changed += lat.layer[k] != p.layer[k];
    EXPECT_EQ(changed, *c) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Effects, EffectCase, ::testing::ValuesIn(known_effects()),
                         [](const auto& info) { return info.param; });

TEST(EffectCase, EveryRegisteredEffectHasACase) {
  for (const auto& n : known_effects()) EXPECT_TRUE(fs::exists(case_file(n))) << n;
}

}  // namespace
