// All four effects together on a small reference TBC cell (docs/conventions.md case 3, 2000 discs)
// over the reference thermal cycle: it runs through, stays finite, converts oxide during the dwell
// only, and creep relaxes the interface stresses between A (end of heating) and C (end of dwell).
#include <gtest/gtest.h>

#include <cmath>

#include "effects_test_util.hpp"
#include "tbc/core/log.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/materials/material_file.hpp"
#include "tgo_growth/tgo_growth.hpp"

namespace {
using namespace tbc;

TEST(ReferenceCell, FourEffectsOverTheThermalCycle) {
  set_quiet(true);
  PackOptions po;
  po.rcp.particles = 2000;
  po.rcp.seed = 2;
  po.rcp.edges = PackingEdges::kWalls;
  const Packing pk = make_packing(*make_reference_cell_domain(), po);
  const MaterialSet mats = read_material_set(std::string(TBC_SOURCE_DIR) + "/" + kDefaultMaterialsFile);
  const double ratio = test::micro_ratio(test::rectangle_packing(1e-5, 1e-5, 1000), 0.5);
  std::map<std::uint8_t, MicroMaterial> micro;
  for (std::uint8_t l : {kBondCoat, kOxide, kTopCoat}) micro[l] = {mats.by_label(l).E(25) * ratio, 0.5, 1.0};
  Lattice lat = build_lattice(pk, micro);
  const DofMap map = make_dof_map(lat, {{BcKind::kSymmetry, "bottom", {}, {}, {}, {}},
                                        {BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                        {BcKind::kCoupled, "right", {}, {}, {}, {}}});
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  auto fx = parse_effects(
      "[effects.thermal_expansion]\n[effects.temperature_dependent_elasticity]\n"
      "[effects.norton_creep]\n[effects.tgo_growth]\n", "cell.toml");
  TimeLoopOptions opt;
  opt.output_times = {kCycleA, kCycleB, kCycleC, kCycleD};
  opt.max_increment = 30;  // ramps in 10 increments
  std::vector<double> bc_vm;  // mean von Mises of the BC at A, B, C, D
  std::vector<std::size_t> converted;
  bool finite = true;
  opt.on_output = [&](const TimeLoopFrame& f) {
    double s = 0;
    std::size_t c = 0;
    for (std::size_t p = 0; p < lat.particles(); ++p) {
      const double v = von_mises(f.stress->xx[p], f.stress->yy[p], f.stress->xy[p]);
      finite = finite && std::isfinite(v);
      if (lat.layer[p] == kBondCoat) {
        s += v;
        ++c;
      }
    }
    bc_vm.push_back(s / double(c));
    converted.push_back(dynamic_cast<const TgoGrowth*>((*f.effects)[3].get())->converted());
  };
  const auto rep = run_time_loop(lat, map, mats, micro, load, TemperatureHistory::preset("reference_cycle"), fx, opt);
  std::printf("BC mean von Mises A %.3g B %.3g C %.3g D %.3g MPa; converted %zu; %zu steps, %zu rejected, "
              "%zu factorisations, %zu refinement iterations, %.1f s\n",
              bc_vm[0] / 1e6, bc_vm[1] / 1e6, bc_vm[2] / 1e6, bc_vm[3] / 1e6, converted.back(), rep.steps, rep.rejected,
              rep.factorisations, rep.refinement_iterations, rep.wall_seconds);
  EXPECT_TRUE(finite);
  EXPECT_EQ(converted[0], 0u);                // no oxidation during heating (T < 1100 degC)
  EXPECT_GT(converted[2], converted[1]);      // growth continues through the dwell
  // Conversions come in batches (conversion_step, half a mean radius of growth) and the last one
  // when oxidation stops, on cooling: at D exactly the TC particles within h(10 h) are oxide.
  const auto* growth = dynamic_cast<const TgoGrowth*>(fx[3].get());
  const double h_end = growth->thickening(36000.0);
  std::size_t within = 0;
  for (double d : growth->distance()) within += d >= 0 && d <= h_end;
  EXPECT_EQ(converted[3], within);
  EXPECT_LE(converted[2], within);
  EXPECT_LT(bc_vm[2], 0.5 * bc_vm[0]);        // creep relaxes the BC (tau ~ 1 min) during the 10 h
  EXPECT_GT(bc_vm[3], bc_vm[2]);              // cooling builds stress again
}

}  // namespace
