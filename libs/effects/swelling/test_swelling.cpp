// swelling against theory, and the effect interface it exercises (state it owns, an output field
// it declares): a free body swells by rate t without stress; a bar clamped along x and free in y
// (plane stress) carries sigma_xx = -E rate t; a checkpointed and resumed run equals the
// uninterrupted one bit for bit; through simulate's route the results file holds swelling_strain
// with its unit, and post reads it with that unit.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "effects_test_util.hpp"
#include "swelling/swelling.hpp"
#include "tbc/core/log.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/post/fields.hpp"
#include "tbc/scene/run.hpp"
#include "tbc/solver/boundary.hpp"
#include "tbc/solver/calibration.hpp"

namespace {
using namespace tbc;
namespace fs = std::filesystem;

constexpr double kE = 100e9, kRmu = 0.5, kRate = 1e-6, kEnd = 100;  // eps_s(kEnd) = 1e-4

struct SwellRun {
  std::vector<double> u;
  ParticleStress stress;
  std::vector<double> field;  ///< swelling_strain of the last frame
};

/// A single-layer lattice of 1000 discs whose macroscopic modulus is kE.
struct Body {
  Packing pk;
  std::map<std::uint8_t, MicroMaterial> micro;
  MaterialSet mats;
  explicit Body(PackingEdges edges) : pk(test::rectangle_packing(1e-5, 1e-5, 1000, 7, -1, edges)) {
    micro = {{kBondCoat, {kE * test::micro_ratio(pk, kRmu), kRmu, 1.0}}};
    mats.add(test::constant_layer("BC", 1, kE, 0.3, 0.0));
  }
};

/// Swelling from 0 to kEnd, outputs at kEnd / 4 ...; `opt` may carry checkpoint hooks.
SwellRun swell(Lattice& lat, const Body& b, const std::vector<BoundaryCondition>& bcs, TimeLoopOptions opt = {}) {
  const DofMap map = make_dof_map(lat, bcs);
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  std::vector<std::unique_ptr<Effect>> fx;
  fx.push_back(make_effect("swelling", "rate = " + std::to_string(kRate)));
  opt.output_times = {0.25 * kEnd, 0.5 * kEnd, 0.75 * kEnd, kEnd};
  SwellRun run;
  opt.on_output = [&](const TimeLoopFrame& f) {
    run.u = *f.u;
    run.stress = *f.stress;
    std::map<std::string, std::vector<double>> fields;
    add_effect_fields(f, fields);
    run.field = fields.at("swelling_strain");
  };
  run_time_loop(lat, map, b.mats, b.micro, load, TemperatureHistory::constant(25), fx, opt);
  return run;
}

TEST(Swelling, FreeBodySwellsByRateTimesTimeWithoutStress) {
  const Body b(PackingEdges::kWalls);
  Lattice lat = build_lattice(b.pk, b.micro);
  const SwellRun r = swell(lat, b, {{BcKind::kFixed, "nearest:5e-6,5e-6", {}, {}, {}, {}}});
  const double eps = kRate * kEnd;
  const AverageStrain e = average_strain(lat, r.u);
  // A uniform eigenstrain is exactly stress-free: round-off only (1e-9), as thermal expansion.
  EXPECT_LT(std::max(std::abs(e.xx - eps), std::abs(e.yy - eps)) / eps, 1e-9) << e.xx << " " << e.yy;
  EXPECT_NEAR(e.xy, 0.0, 1e-9 * eps);
  double smax = 0;
  for (std::size_t p = 0; p < lat.particles(); ++p)
    smax = std::max({smax, std::abs(r.stress.xx[p]), std::abs(r.stress.yy[p]), std::abs(r.stress.xy[p])});
  EXPECT_LT(smax, 1e-6 * kE * eps) << "max |sigma| " << smax;
  ASSERT_EQ(r.field.size(), lat.particles());
  for (double v : r.field) EXPECT_NEAR(v, eps, 1e-12 * eps);  // four increments of rate dt
}

TEST(Swelling, ClampedBarReachesMinusERateTime) {
  // As thermal_expansion's clamped bar: cut edges, x held by symmetry on both sides, y free.
  const Body b(PackingEdges::kPeriodicCut);
  Lattice lat = build_lattice(b.pk, b.micro);
  BoundaryCondition pin{BcKind::kPrescribed, "nearest:0,5e-6", {}, {}, 0.0, {}};
  const SwellRun r = swell(lat, b, {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "right", {}, {}, {}, {}}, pin});
  const AverageStress s = average_stress(lat, r.stress, interior_particles(lat, 3 * lat.mean_radius));
  const double theory = -kE * kRate * kEnd;
  const double err = std::abs(s.xx - theory) / std::abs(theory);
  // Uniaxial plane stress: sigma_xx = -E eps_s within 2 % (the calibration of E_mu, as for thermal strain).
  RecordProperty("clamped_stress_rel_error", std::to_string(err));
  EXPECT_LT(err, 0.02) << "sxx " << s.xx << " theory " << theory;
  EXPECT_LT(std::abs(s.yy), 0.02 * std::abs(theory));  // free in y
}

TEST(Swelling, ResumedRunEqualsTheUninterruptedOneBitForBit) {
  const Body b(PackingEdges::kPeriodicCut);
  const std::vector<BoundaryCondition> bcs = {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "right", {}, {}, {}, {}},
                                              {BcKind::kPrescribed, "nearest:0,5e-6", {}, {}, 0.0, {}}};
  Lattice whole = build_lattice(b.pk, b.micro);
  const SwellRun ref = swell(whole, b, bcs);
  // Interrupted after the second increment: the checkpoint holds the effect's own state.
  Archive saved;
  TimeLoopOptions first;
  first.checkpoint_due = [](std::size_t steps) { return steps == 2; };
  first.on_checkpoint = [&](Archive& a) { saved = a; };
  Lattice a = build_lattice(b.pk, b.micro);
  swell(a, b, bcs, first);
  ASSERT_TRUE(saved.has("effect/0_swelling/strain"));
  EXPECT_EQ(saved.reals("effect/0_swelling/strain")[0], 0.0 + kRate * (0.25 * kEnd) + kRate * (0.5 * kEnd - 0.25 * kEnd));
  TimeLoopOptions second;
  second.resume = &saved;
  Lattice c = build_lattice(b.pk, b.micro);
  const SwellRun resumed = swell(c, b, bcs, second);
  EXPECT_EQ(resumed.u, ref.u);
  EXPECT_EQ(resumed.stress.xx, ref.stress.xx);
  EXPECT_EQ(resumed.field, ref.field);
}

// Through simulate's route: the results file stores swelling_strain with its unit and
// description, and post reads the field and its unit from there.
TEST(Swelling, ResultsFileCarriesTheFieldWithItsUnit) {
  set_quiet(true);
  const fs::path dir = fs::temp_directory_path() / ("tbc_swelling_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  PackOptions o;
  o.rcp.particles = 400;
  o.rcp.seed = 5;
  write_packing(dir / "packing.h5", make_packing(*make_rectangle_domain(1e-5, 1e-5), o));
  std::ofstream(dir / "scene.toml") << "packing = \"packing.h5\"\n"
                                    << "calibration = \"" TBC_SOURCE_DIR "/data/calibration/rcp_s0.3.json\"\n"
                                    << "material_tables = \"" TBC_SOURCE_DIR "/data/materials/tbc_paper.toml\"\n"
                                    << "[materials.BC]\nE = 183e9\nnu = 0.3\n"
                                    << "[[bc]]\nset = \"nearest:5e-6,5e-6\"\ntype = \"fixed\"\n"
                                    << "[temperature]\nconstant = 25\n"
                                    << "[output]\ntimes = [0, 50, 100]\n"
                                    << "[effects.swelling]\nrate = 1e-6\n";
  run_scene(read_scene(dir / "scene.toml"), dir / "results.h5");
  const ResultsFile r(dir / "results.h5");
  ASSERT_EQ(r.frames(), 3u);
  const FieldSpec spec = r.field_spec(2, "swelling_strain");
  EXPECT_EQ(spec.unit, "1");
  EXPECT_EQ(spec.description, "isotropic swelling eigenstrain eps_s = rate t");
  const post::FieldValues f = post::field(r, 2, "swelling_strain");
  EXPECT_EQ(f.unit, "1");
  EXPECT_EQ(f.display_unit, "1");
  for (double v : f.values) EXPECT_NEAR(v, 1e-4, 1e-12 * 1e-4);  // rate t at t = 100 s
  EXPECT_EQ(post::field(r, 0, "swelling_strain").values, std::vector<double>(r.particles().size(), 0.0));
  EXPECT_EQ(post::field(r, 2, "sxx").display_unit, "MPa");  // a core field, unit from the file
  fs::remove_all(dir);
}

}  // namespace
