// tgo_growth_strain (issue 4: growth strain of the new oxide, a separate effect, off unless
// listed). A 600-disc strip, oxide below and top coat above a flat interface at half height, held
// at ux = 0 on both side edges and uy = 0 at the bottom, top free; at 1100 degC tgo_growth turns
// the top coat within 1 um of the interface into oxide. Theory (plane stress, the strip uniform
// in x, so eps_xx = 0 everywhere): a lateral growth strain e_l gives sigma_xx = -E_TGO e_l in the
// converted band and nothing elsewhere; a normal growth strain only lifts the free top (no
// stress). Tolerance 3 % of E_TGO e: the means over interior particles of a random lattice
// (4800 discs, band means within 1.5 % at this size). Measured: see docs/effects.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "effects_test_util.hpp"
#include "tbc/core/archive.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"

namespace {
using namespace tbc;

constexpr double kEox = 380e9;

struct Strip {
  Packing pk;
  std::vector<std::uint8_t> initial;
  Lattice lat;
  MaterialSet mats;
  std::map<std::uint8_t, MicroMaterial> micro;
  std::vector<std::vector<double>> u;  ///< per output
  ParticleStress stress;               ///< at the last output
  TimeLoopReport report;
  /// 4800 discs: per-particle Zhou stress scatters by tens of percent, and band means over the
  /// ~400 interior particles are within about 1.5 % of the continuum value at this size (1200
  /// discs: 5 %, measured).
  explicit Strip(int particles = 4800) : pk(test::rectangle_packing(6e-6, 6e-6, particles, 4, 3e-6)) {
    for (auto& l : pk.layer) if (l == kBondCoat) l = kOxide;  // oxide below, top coat above
    initial = pk.layer;
    const double ratio = test::micro_ratio(pk, 0.5);
    micro = {{kOxide, {kEox * ratio, 0.5, 1.0}}, {kTopCoat, {17.5e9 * ratio, 0.5, 1.0}}};
    lat = build_lattice(pk, micro);
    mats.add(test::constant_layer("TGO", 2, kEox, 0.27, 8e-6));
    mats.add(test::constant_layer("TC", 3, 17.5e9, 0.2, 10e-6));
  }
  void run(const std::string& growth_strain, std::vector<double> times = {0, 100}, const std::function<void(TimeLoopOptions&)>& more = {}) {
    const DofMap map = make_dof_map(lat, {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "right", {}, {}, {}, {}},
                                          {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}});
    MechanicalLoad load;
    load.f_unit.assign(lat.dofs(), 0.0);
    // h = K sqrt(t): 2 um after 100 s at 1100 degC, converted at every increment.
    auto fx = parse_effects("[effects.tgo_growth]\ngrowth_constant = 2e-7\nconversion_step = 0\n" + growth_strain, "strip.toml");
    TimeLoopOptions opt;
    opt.output_times = std::move(times);
    opt.on_output = [&](const TimeLoopFrame& f) { u.push_back(*f.u), stress = *f.stress; };
    if (more) more(opt);
    report = run_time_loop(lat, map, mats, micro, load, TemperatureHistory::constant(1100), fx, opt);
  }
  /// Mean of a stress component over interior particles (x within 1.5 um of the centre, y in the
  /// given band), of the converted ones (TC turned TGO) or of the others.
  double mean(const std::vector<double>& s, double y0, double y1, bool converted) const {
    double sum = 0;
    int n = 0;
    for (std::size_t p = 0; p < lat.particles(); ++p) {
      const bool conv = initial[p] == kTopCoat && lat.layer[p] == kOxide;
      if (conv != converted || std::abs(lat.x0[p] - 3e-6) > 1.5e-6 || lat.y0[p] < y0 || lat.y0[p] > y1) continue;
      sum += s[p], ++n;
    }
    EXPECT_GT(n, 5);
    return sum / n;
  }
};

TEST(TgoGrowthStrain, LateralStrainOfTheNewOxideMatchesTheClampedStripSolution) {
  Strip s;
  const double el = 1e-3;
  s.run("[effects.tgo_growth_strain]\nlateral_strain = 1e-3\n");
  const double band = s.mean(s.stress.xx, 3.5e-6, 4.5e-6, true);
  std::printf("lateral growth strain 1e-3: band sigma_xx %.1f MPa (theory %.1f)\n", band / 1e6, -kEox * el / 1e6);
  EXPECT_NEAR(band, -kEox * el, 0.03 * kEox * el) << "mean sigma_xx in the converted band";
  EXPECT_NEAR(s.mean(s.stress.yy, 3.5e-6, 4.5e-6, true), 0.0, 0.03 * kEox * el);
  EXPECT_NEAR(s.mean(s.stress.xx, 5.4e-6, 6e-6, false), 0.0, 0.03 * kEox * el) << "top coat above the band";
  EXPECT_NEAR(s.mean(s.stress.xx, 0.5e-6, 2.5e-6, false), 0.0, 0.03 * kEox * el) << "original oxide below";
}

TEST(TgoGrowthStrain, NormalStrainOnlyLiftsTheFreeTop) {
  Strip s;
  const double en = 5e-3;
  s.run("[effects.tgo_growth_strain]\nnormal_strain = 5e-3\n");
  EXPECT_NEAR(s.mean(s.stress.xx, 3.5e-6, 4.5e-6, true), 0.0, 0.03 * kEox * en);
  EXPECT_NEAR(s.mean(s.stress.yy, 3.5e-6, 4.5e-6, true), 0.0, 0.03 * kEox * en);
  // The top lifts by about e_n times the band's thickness (2 um; the band edges are rough).
  double top = 0;
  int n = 0;
  for (std::size_t p = 0; p < s.lat.particles(); ++p)
    if (s.lat.y0[p] > 5.5e-6) top += s.u.back()[3 * p + 1], ++n;
  EXPECT_NEAR(top / n, en * 2e-6, 0.15 * en * 2e-6);
}

TEST(TgoGrowthStrain, ZeroStrainChangesNothingAndResumesBitIdentical) {
  Strip plain(1200), zero(1200);
  plain.run("");
  zero.run("[effects.tgo_growth_strain]\n");
  ASSERT_EQ(plain.u.size(), zero.u.size());
  EXPECT_EQ(std::memcmp(plain.u.back().data(), zero.u.back().data(), plain.u.back().size() * sizeof(double)), 0);
  // Checkpoint after the first of three increments, resume on a fresh lattice: same bits.
  Strip full(1200), part(1200);
  std::vector<Archive> saved;
  const std::string fx = "[effects.tgo_growth_strain]\nlateral_strain = 1e-3\nnormal_strain = 2e-3\n";
  full.run(fx, {0, 30, 60, 100}, [&](TimeLoopOptions& o) {
    o.checkpoint_due = [](std::size_t k) { return k == 1; };
    o.on_checkpoint = [&](Archive& a) { saved.push_back(a); };
  });
  ASSERT_EQ(saved.size(), 1u);
  part.run(fx, {0, 30, 60, 100}, [&](TimeLoopOptions& o) { o.resume = &saved[0]; });
  EXPECT_EQ(std::memcmp(part.u.back().data(), full.u.back().data(), full.u.back().size() * sizeof(double)), 0);
  EXPECT_EQ(part.lat.layer, full.lat.layer);
}

}  // namespace
