// simulate with effects: a scene's [effects] tables run the libs/effects time loop and its frames
// carry the temperature. Free heating of a single-layer body through the whole simulate route:
// it must expand by alpha(T) (T - T0) with no stress (issue 4: stress below 1e-6 of E alpha dT).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/scene/run.hpp"

namespace fs = std::filesystem;

namespace {
fs::path write_case(const std::string& name, const std::string& effects) {
  const auto dir = fs::temp_directory_path() / ("tbc_scene_fx_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  tbc::PackOptions o;
  o.rcp.particles = 800;
  o.rcp.seed = 5;
  tbc::write_packing(dir / "packing.h5", tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 1e-5), o));
  std::ofstream(dir / "scene.toml") << "packing = \"packing.h5\"\n"
                                    << "calibration = \"" TBC_SOURCE_DIR "/data/calibration/rcp_s0.3.json\"\n"
                                    << "material_tables = \"" TBC_SOURCE_DIR "/data/materials/tbc_paper.toml\"\n"
                                    << "[materials.BC]\nE = 183e9\nnu = 0.3\n"
                                    << "[[bc]]\nset = \"nearest:5e-6,5e-6\"\ntype = \"fixed\"\n"
                                    << "[temperature]\ntimes = [0, 100]\nvalues = [25, 1100]\n"
                                    << "[output]\ntimes = [0, 50, 100]\n"
                                    << "[[probe]]\nname = \"centre\"\nx = 5e-6\ny = 5e-6\n"
                                    << effects;
  return dir;
}
}  // namespace

TEST(SceneEffects, FreeHeatingExpandsWithoutStress) {
  tbc::set_quiet(true);
  const auto dir = write_case("free", "[effects.thermal_expansion]\n");
  const auto scene = tbc::read_scene(dir / "scene.toml");
  ASSERT_TRUE(scene.has_effects);
  const auto summary = tbc::run_scene(scene, dir / "results.h5");
  ASSERT_TRUE(summary.contains("effects"));
  EXPECT_EQ(summary["effects"][0], "thermal_expansion");
  const auto r = tbc::read_results(dir / "results.h5");
  ASSERT_EQ(r.frames(), 3u);
  ASSERT_TRUE(r.has_temperature());
  EXPECT_DOUBLE_EQ(*r.frame_info(2).temperature, 1100.0);
  const auto f = r.read_frame(2, {"ux", "uy", "sxx", "syy", "sxy"});
  // One disc near the centre is fixed (ux = uy = theta = 0): the body is otherwise free. (Symmetry
  // on a cut edge would hold discs whose centres are not on the edge line, and stress them.)
  const auto probe = r.read_probe("centre");
  const auto c = std::size_t(probe.particle);
  std::vector<double> x = r.particles().x, y = r.particles().y;
  const double xc = x[c], yc = y[c];
  for (auto& v : x) v -= xc;
  for (auto& v : y) v -= yc;
  // BC table: alpha = 16e-6 /degC held beyond its last point (900 degC); secant, T0 = 25 degC.
  const double strain = 16e-6 * (1100 - 25);
  const double E = 183e9, scale = E * strain;
  double worst_stress = 0, worst_strain = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    worst_stress = std::max({worst_stress, std::abs(f.field("sxx")[p]), std::abs(f.field("syy")[p]), std::abs(f.field("sxy")[p])});
    if (std::abs(x[p]) > 2e-6) worst_strain = std::max(worst_strain, std::abs(f.field("ux")[p] / x[p] - strain) / strain);
    if (std::abs(y[p]) > 2e-6) worst_strain = std::max(worst_strain, std::abs(f.field("uy")[p] / y[p] - strain) / strain);
  }
  EXPECT_LT(worst_stress, 1e-6 * scale) << "largest stress " << worst_stress << " Pa";
  EXPECT_LT(worst_strain, 1e-6);
  ASSERT_EQ(probe.series.at("temperature").size(), 3u);
  EXPECT_DOUBLE_EQ(probe.series.at("temperature")[1], 562.5);  // halfway through the linear ramp
  fs::remove_all(dir);
}

// The results file keeps every effect of the run, in the scene's order, with its resolved
// parameters: those the scene sets and the defaults of those it leaves out.
TEST(SceneEffects, ResultsFileHoldsTheResolvedParameters) {
  tbc::set_quiet(true);
  const auto dir = write_case("params", "[effects.temperature_dependent_elasticity]\nrefactor_threshold = 0.05\n"
                                        "[effects.thermal_expansion]\n[effects.norton_creep]\n");
  {  // held at 25 degC, below the creep onset: the run only has to write its frames
    std::ifstream in(dir / "scene.toml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    text.replace(text.find("values = [25, 1100]"), 19, "values = [25, 25]");
    std::ofstream(dir / "scene.toml") << text;
  }
  tbc::run_scene(tbc::read_scene(dir / "scene.toml"), dir / "results.h5");
  const auto fx = tbc::read_results(dir / "results.h5").effects();
  ASSERT_EQ(fx.size(), 3u);
  EXPECT_EQ(fx[0].name, "temperature_dependent_elasticity");
  ASSERT_EQ(fx[0].parameters.size(), 1u);
  EXPECT_EQ(fx[0].parameters[0].first, "refactor_threshold");
  EXPECT_EQ(fx[0].parameters[0].second, "0.05 -");
  EXPECT_EQ(fx[1].name, "thermal_expansion");
  EXPECT_TRUE(fx[1].parameters.empty());
  EXPECT_EQ(fx[2].name, "norton_creep");
  const auto defaults = tbc::describe_params(tbc::effect_schema("norton_creep"), tbc::default_params(tbc::effect_schema("norton_creep")));
  ASSERT_EQ(fx[2].parameters.size(), defaults.size());
  for (const auto& [key, value] : fx[2].parameters)
    EXPECT_NE(std::find(defaults.begin(), defaults.end(), key + " = " + value), defaults.end()) << key << " = " << value;
  fs::remove_all(dir);
}

TEST(SceneEffects, UnknownEffectNamesTheKnownOnes) {
  const auto dir = write_case("unknown", "[effects.thermal_expansoin]\n");
  const auto scene = tbc::read_scene(dir / "scene.toml");
  try {
    tbc::run_scene(scene, dir / "results.h5");
    FAIL() << "unknown effect accepted";
  } catch (const tbc::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("thermal_expansoin"), std::string::npos) << m;
    EXPECT_NE(m.find("thermal_expansion"), std::string::npos) << m;  // suggested / listed
  }
  EXPECT_FALSE(fs::exists(dir / "results.h5"));
  fs::remove_all(dir);
}

TEST(SceneEffects, EffectsNeedMaterialTables) {
  const auto dir = write_case("tables", "[effects.thermal_expansion]\n");
  std::ifstream in(dir / "scene.toml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  in.close();
  text.erase(text.find("material_tables"), text.find('\n', text.find("material_tables")) - text.find("material_tables") + 1);
  std::ofstream(dir / "scene.toml") << text;
  try {
    tbc::read_scene(dir / "scene.toml");
    FAIL() << "scene without material tables accepted";
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("material_tables"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
