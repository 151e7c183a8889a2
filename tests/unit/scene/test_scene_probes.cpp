// Averaged probes (issue 7): a probe's series are the mean over the particles of its layer within
// its radius, with the count and the standard deviation; checked against a hand computation from
// the frame fields of the same run. Also the scene keys radius and layer and their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/lattice/stress_recovery.hpp"
#include "tbc/scene/run.hpp"
#include "tbc/scene/scene.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kInputs = TBC_SOURCE_DIR "/tests/cli/inputs";

fs::path write_case(const std::string& name, const std::string& probes) {
  const auto dir = fs::temp_directory_path() / ("tbc_scene_probes_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"sim_packing.h5", "sim_calibration.json"}) fs::copy_file(kInputs / f, dir / f);
  std::ifstream in(kInputs / "sim_good.toml");
  const std::string base((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "scene.toml") << base << "[output]\ntimes = [0.5, 1.0]\n[time]\nfunction = \"ramp\"\n" << probes;
  return dir;
}

std::string error_of(const fs::path& scene) {
  try {
    tbc::read_scene(scene);
  } catch (const tbc::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(SceneProbes, ParsesRadiusAndLayerWithDefaults) {
  const auto dir = write_case("parse", "[[probe]]\nname = \"A\"\nx = 1e-6\ny = 2e-6\n"
                                       "[[probe]]\nname = \"B\"\nx = 0\ny = 0\nradius = 5e-7\nlayer = \"TGO\"\n");
  const auto s = tbc::read_scene(dir / "scene.toml");
  ASSERT_EQ(s.probes.size(), 2u);
  EXPECT_DOUBLE_EQ(s.probes[0].radius, tbc::kDefaultProbeRadius);
  EXPECT_DOUBLE_EQ(tbc::kDefaultProbeRadius, 2.5e-7);
  EXPECT_EQ(s.probes[0].layer, 0);  // default: the nearest particle's layer, resolved by the run
  EXPECT_DOUBLE_EQ(s.probes[1].radius, 5e-7);
  EXPECT_EQ(s.probes[1].layer, tbc::kOxide);
  fs::remove_all(dir);
}

TEST(SceneProbes, BadKeysAreNamed) {
  auto dir = write_case("bad_layer", "[[probe]]\nname = \"A\"\nx = 0\ny = 0\nlayer = \"TCC\"\n");
  EXPECT_NE(error_of(dir / "scene.toml").find("[[probe]] layer: \"TCC\": unknown layer; did you mean \"TC\"?"), std::string::npos)
      << error_of(dir / "scene.toml");
  fs::remove_all(dir);
  dir = write_case("bad_radius", "[[probe]]\nname = \"A\"\nx = 0\ny = 0\nradius = -1e-7\n");
  EXPECT_NE(error_of(dir / "scene.toml").find("[[probe]] radius: = -1e-07: must be > 0"), std::string::npos) << error_of(dir / "scene.toml");
  fs::remove_all(dir);
  dir = write_case("twice", "[[probe]]\nname = \"A\"\nx = 0\ny = 0\n[[probe]]\nname = \"A\"\nx = 1e-6\ny = 0\n");
  EXPECT_NE(error_of(dir / "scene.toml").find("already defined"), std::string::npos) << error_of(dir / "scene.toml");
  fs::remove_all(dir);
  dir = write_case("typo", "[[probe]]\nname = \"A\"\nx = 0\ny = 0\nradus = 1e-7\n");
  EXPECT_NE(error_of(dir / "scene.toml").find("did you mean \"radius\"?"), std::string::npos) << error_of(dir / "scene.toml");
  fs::remove_all(dir);
}

TEST(SceneProbes, MeanCountAndScatterMatchAHandComputation) {
  tbc::set_quiet(true);
  const double R = 1.2e-6, x0 = 2.5e-6, y0 = 2.5e-6;
  const auto dir = write_case("mean", "[[probe]]\nname = \"M\"\nx = 2.5e-6\ny = 2.5e-6\nradius = 1.2e-6\n"
                                      "[[probe]]\nname = \"EMPTY\"\nx = 2.5e-6\ny = 2.5e-6\nlayer = \"TC\"\n");
  tbc::run_scene(tbc::read_scene(dir / "scene.toml"), dir / "results.h5");
  const tbc::ResultsFile r(dir / "results.h5");
  const auto& p = r.particles();
  double mean_radius = 0;
  for (double rad : p.radius) mean_radius += rad / double(p.size());
  const auto m = r.read_probe("M");
  EXPECT_DOUBLE_EQ(m.radius, R);
  EXPECT_EQ(m.layer, p.layer[std::size_t(m.particle)]);  // the nearest particle's layer
  for (const char* s : {"time", "count", "ux", "uy", "sxx", "syy", "sxy", "von_mises", "scatter_sxx", "scatter_syy",
                        "scatter_sxy", "scatter_von_mises", "mean_sxx", "mean_syy", "mean_sxy", "se_sxx", "se_syy", "se_sxy",
                        "fit_count"})
    ASSERT_TRUE(m.series.count(s)) << s;
  for (std::size_t k = 0; k < r.frames(); ++k) {
    const auto f = r.read_frame(k, {"ux", "sxx", "syy", "sxy", "von_mises"});
    const auto layer = r.layer(k);
    // By hand: the particles of the layer within R of the point.
    std::size_t n = 0;
    double sx = 0, sy = 0, sxy = 0, su = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (std::hypot(p.x[i] - x0, p.y[i] - y0) > R || layer[i] != m.layer) continue;
      ++n;
      sx += f.field("sxx")[i], sy += f.field("syy")[i], sxy += f.field("sxy")[i], su += f.field("ux")[i];
    }
    ASSERT_GT(n, 10u) << "the radius should hold many particles";
    const double mx = sx / double(n), my = sy / double(n), mxy = sxy / double(n);
    double v = 0, vm_mean = 0, vv = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::hypot(p.x[i] - x0, p.y[i] - y0) <= R && layer[i] == m.layer) v += std::pow(f.field("sxx")[i] - mx, 2), vm_mean += f.field("von_mises")[i];
    vm_mean /= double(n);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::hypot(p.x[i] - x0, p.y[i] - y0) <= R && layer[i] == m.layer) vv += std::pow(f.field("von_mises")[i] - vm_mean, 2);
    const double scale = std::abs(mx);
    ASSERT_GT(scale, 0);
    EXPECT_EQ(m.series.at("count")[k], double(n));
    EXPECT_NEAR(m.series.at("mean_sxx")[k], mx, 1e-12 * scale);
    EXPECT_NEAR(m.series.at("mean_syy")[k], my, 1e-12 * scale);
    EXPECT_NEAR(m.series.at("mean_sxy")[k], mxy, 1e-12 * scale);
    EXPECT_NEAR(m.series.at("ux")[k], su / double(n), 1e-12 * std::abs(su / double(n)));
    EXPECT_NEAR(m.series.at("scatter_sxx")[k], std::sqrt(v / double(n)), 1e-9 * scale);
    EXPECT_NEAR(m.series.at("scatter_von_mises")[k], std::sqrt(vv / double(n)), 1e-9 * scale);
    // The stress series are the recovered values: the default quadratic fit over the default
    // radius, computed here by hand from the frame (no symmetry line: the case's edges are
    // symmetry conditions, not mirror images; one layer: no interface particle).
    tbc::Probe spec;
    spec.radius = R;
    const tbc::PointRecovery fit(x0, y0, tbc::probe_fit_radius(spec, mean_radius), tbc::kDefaultProbeFit, std::uint8_t(m.layer), p.x, p.y,
                                 p.radius, layer, {}, mean_radius);
    const auto fx = fit.evaluate(f.field("sxx"), false), fy = fit.evaluate(f.field("syy"), false),
               fxy = fit.evaluate(f.field("sxy"), true);
    EXPECT_EQ(m.series.at("fit_count")[k], double(fit.particles()));
    EXPECT_NEAR(m.series.at("sxx")[k], fx.value, 1e-9 * scale);
    EXPECT_NEAR(m.series.at("syy")[k], fy.value, 1e-9 * scale);
    EXPECT_NEAR(m.series.at("sxy")[k], fxy.value, 1e-9 * scale);
    EXPECT_NEAR(m.series.at("se_sxx")[k], fx.standard_error, 1e-9 * scale);
    EXPECT_NEAR(m.series.at("von_mises")[k], tbc::von_mises(fx.value, fy.value, fxy.value), 1e-9 * scale);  // of the recovered stress
    // Uniaxial tension of 1e6 Pa x load factor: the mean over many particles is near it, and the
    // recovered value within four of its standard errors (a uniform field: no bias to fit).
    const double s0 = 1e6 * r.frame_info(k).load_factor;
    EXPECT_NEAR(mx, s0, 0.25 * s0);
    EXPECT_GT(fx.standard_error, 0.0);
    EXPECT_NEAR(fx.value, s0, 4 * fx.standard_error);
    EXPECT_NEAR(fxy.value, 0.0, 4 * fxy.standard_error);
  }
  // No TC particle anywhere: count 0 and zeros (never NaN).
  const auto e = r.read_probe("EMPTY");
  EXPECT_EQ(e.layer, tbc::kTopCoat);
  for (std::size_t k = 0; k < r.frames(); ++k) {
    EXPECT_EQ(e.series.at("count")[k], 0.0);
    EXPECT_EQ(e.series.at("sxx")[k], 0.0);
    EXPECT_EQ(e.series.at("scatter_sxx")[k], 0.0);
  }
  fs::remove_all(dir);
}
