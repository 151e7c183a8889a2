// temperature_dependent_elasticity: a clamped bar heated with E(T) falling to half reaches
// sigma = -E(T) alpha dT; reusing the factor with iterative refinement gives the same answer as
// refactorising at every change, with fewer factorisations.
#include <gtest/gtest.h>

#include <cmath>

#include "effects_test_util.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"

namespace {
using namespace tbc;

struct Result {
  double sxx = 0;
  TimeLoopReport rep;
};

Result clamped(const std::string& tde_table) {
  const Packing pk = test::rectangle_packing(1e-5, 1e-5, 1000, 7, -1, PackingEdges::kPeriodicCut);
  const double ratio = test::micro_ratio(pk, 0.5);
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {100e9 * ratio, 0.5, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  MaterialSet mats;
  mats.add(MaterialTable("BC", 1, PiecewiseLinear({25, 1100}, {100e9, 50e9}), PiecewiseLinear(0.3),
                         PiecewiseLinear(12e-6), PiecewiseLinear(), PiecewiseLinear(), 700));
  const DofMap map = make_dof_map(lat, {{BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                        {BcKind::kSymmetry, "right", {}, {}, {}, {}},
                                        {BcKind::kPrescribed, "nearest:0,5e-6", {}, {}, 0.0, {}}});
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  std::vector<std::unique_ptr<Effect>> fx;
  fx.push_back(make_effect("thermal_expansion", ""));
  fx.push_back(make_effect("temperature_dependent_elasticity", tde_table));
  TimeLoopOptions opt;
  opt.output_times = {100};
  opt.max_increment = 2;  // 50 increments of 21.5 degC: 1.3-2.7 % modulus change each
  Result r;
  const auto ids = interior_particles(lat, 3 * lat.mean_radius);
  opt.on_output = [&](const TimeLoopFrame& f) { r.sxx = average_stress(lat, *f.stress, ids).xx; };
  r.rep = run_time_loop(lat, map, mats, micro, load, TemperatureHistory::table({0, 100}, {25, 1100}), fx, opt);
  return r;
}

TEST(TemperatureDependentElasticity, ClampedBarFollowsEOfT) {
  const Result always = clamped("refactor_threshold = 0");
  const Result reuse = clamped("refactor_threshold = 0.2");
  const double theory = -50e9 * 12e-6 * 1075;
  // Issue 4 (clamped body, 2 %), now with E at 1100 degC.
  EXPECT_LT(std::abs(always.sxx - theory), 0.02 * std::abs(theory)) << always.sxx;
  // Reuse with refinement: the same equilibrium (refinement tolerance 1e-11 of |u|; 1e-8 here).
  EXPECT_NEAR(reuse.sxx, always.sxx, 1e-8 * std::abs(theory));
  EXPECT_EQ(always.rep.factorisations, 51u);  // the initial one + one per increment
  EXPECT_LT(reuse.rep.factorisations, always.rep.factorisations);
  EXPECT_GT(reuse.rep.refinement_iterations, 0u);
  std::printf("factorisations %zu vs %zu, refinement iterations %zu, solves %zu vs %zu, %.3f vs %.3f s\n",
              always.rep.factorisations, reuse.rep.factorisations, reuse.rep.refinement_iterations,
              always.rep.solves, reuse.rep.solves, always.rep.wall_seconds, reuse.rep.wall_seconds);
}

}  // namespace
