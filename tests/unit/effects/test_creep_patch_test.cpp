// The patch-test configuration of norton_creep (validation::calibrated_options, docs/effects.md
// "Patch test of the creep law"): the rate law's stress calibrated on the lattice's response to
// uniform stress states (stress_calibration = "uniform_states"), end loads centred on their sides,
// held ends as mirror lines, the relaxation bar's modulus between its grips set to E.
// - Issue 4's cases, all seven, within its 1 % (x and y) at 1000 discs on two packings.
// - Bending, a stress field that is not uniform: the error the calibration does not remove
//   (measured, with the cause), and that it falls with the disc size.
// Layered bodies and plane strain: test_layered_calibration.cpp.
#include <gtest/gtest.h>

#include <cstdio>

#include "tbc/core/errors.hpp"
#include "tbc/effects/effect.hpp"
#include "tbc/effects/registry.hpp"
#include "effects_test_util.hpp"
#include "validation/creep_cases.hpp"

namespace {
using namespace tbc;

void report(const validation::CreepCaseResult& r) {
  ::testing::Test::RecordProperty(r.name + "_max_rel_error", std::to_string(r.max_rel_error));
  std::printf("%s: %zu discs, max_rel_error %.3g (x %.3g, y %.3g), displacement x %.3g y %.3g, %zu steps, %.2f s\n",
              r.name.c_str(), r.particles, r.max_rel_error, r.max_rel_error_x, r.max_rel_error_y, r.disp_rel_error_x,
              r.disp_rel_error_y, r.report.steps, r.wall_seconds);
}

// Issue 4's criteria, 1 % each (x and y; shear and relaxation: their one measure). Measured at
// 1000 discs, seeds 3 / 4: the tensile cases, n = 3 and n = 5 below 1e-9 (the calibrated law
// reads the uniform load exactly in every particle, so the creep is uniform, which is
// stress-free: the patch test), cyclic 0.17 % (the step control at the zero crossings, by
// peak), shear 3e-6, relaxation 0.69 / 0.64 % (its step tolerance 1e-5; 4000 discs: 0.08 %).
// The displacement measures (gauge and loaded edge) agree with the particle means. What this
// does not show is the accuracy of a stress field that varies: BendingIsNotAPatchTest below.
TEST(CreepPatchTest, IssueFourCasesWithinOnePercentAt1000Discs) {
  for (std::uint64_t seed : {3, 4}) {
    validation::CreepCaseOptions o = validation::calibrated_options(1000);
    o.seed = seed;
    for (const char* load : {"constant", "linear", "cyclic"}) {
      const auto r = validation::tensile_creep(load, 1, o);
      report(r);
      EXPECT_LT(r.max_rel_error_x, 0.01) << load << ", seed " << seed;
      EXPECT_LT(r.max_rel_error_y, 0.01) << load << ", seed " << seed;
      EXPECT_LT(r.disp_rel_error_x, 0.01) << load << ", seed " << seed;
      EXPECT_LT(r.edge_rel_error, 0.01) << load << ", seed " << seed;
    }
    for (double n : {3.0, 5.0}) {
      const auto r = validation::tensile_creep("constant", n, o);
      report(r);
      EXPECT_LT(r.max_rel_error_x, 0.01) << "n = " << n << ", seed " << seed;
      EXPECT_LT(r.max_rel_error_y, 0.01) << "n = " << n << ", seed " << seed;
    }
    const auto shear = validation::shear_creep(o);
    report(shear);
    EXPECT_LT(shear.max_rel_error, 0.01) << "seed " << seed;
    const auto relax = validation::stress_relaxation(o);
    report(relax);
    EXPECT_LT(relax.max_rel_error, 0.01) << "seed " << seed;
  }
}

// The same law without the calibration (the halo cells alone) misses n = 5 and relaxation on the
// same packings: the comparison that shows what the calibration does. Measured, seed 3:
// n = 5 x 1.4 %, relaxation (modulus E between the grips) 2.8 %: the halo-smoothed stress keeps a
// few % of scatter, which the fifth power and the relaxation's exp(-3) magnify.
TEST(CreepPatchTest, WithoutTheCalibrationNFiveAndRelaxationMiss) {
  validation::CreepCaseOptions o = validation::calibrated_options(1000);
  o.stress_calibration = "none";
  const auto n5 = validation::tensile_creep("constant", 5, o);
  report(n5);
  EXPECT_GT(n5.max_rel_error_x, 0.01);
  const auto relax = validation::stress_relaxation(o);
  report(relax);
  EXPECT_GT(relax.max_rel_error, 0.01);
}

// Pure bending (bending_creep): the stress varies across the bar, so no uniform state is read
// exactly. Measured (seed 3), creep curvature of the middle half against the Norton beam,
// n = 1: 9.9 % at 1000 discs, 3.3 % at 4000 (without the calibration 12.9 / 3.6 %); n = 3:
// 28 / 4.8 % (31.6 / 10.9 %). The curvature rate falls steadily over the 10 h, which is not the
// stress measure: a creep curvature rotates the material, and the beams resist the difference of
// their end particles' rotations (the creep eigenstrain has no eigen-rotation), so the lattice
// builds a moment against the creep, a couple-stress effect of relative size (r / b)^2 ~ 1 / N.
// Asserted: that it falls at least as 1 / N^(3/4) from 1000 to 4000 discs (measured: by 3.0 x
// for n = 1, 5.8 x for n = 3; 1 / N would be 4 x), and a regression bound at 4000 discs (5 %
// for n = 1), not a criterion of issue 4.
TEST(CreepPatchTest, BendingIsNotAPatchTest) {
  const auto small = validation::bending_creep(1, validation::calibrated_options(1000));
  const auto large = validation::bending_creep(1, validation::calibrated_options(4000));
  report(small);
  report(large);
  EXPECT_GT(small.max_rel_error, 0.02);  // the effect is there: the case can tell
  EXPECT_LT(large.max_rel_error, small.max_rel_error / 2.8);  // 4^(3/4) = 2.83
  EXPECT_LT(large.max_rel_error, 0.05);
}

}  // namespace
