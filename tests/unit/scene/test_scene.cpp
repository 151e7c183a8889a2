// Tests of the scene file and the run loop: a good scene parses and runs (HDF5 frames with the
// documented datasets, summary keys), unknown keys suggest the closest valid key, and the implicit
// and explicit solvers give the same frame through the whole tool chain.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <vector>

#include "tbc/core/errors.hpp"
#include "tbc/io/h5.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/materials/material_file.hpp"
#include "tbc/materials/material_table.hpp"
#include "tbc/scene/run.hpp"
#include "tbc/solver/boundary.hpp"

namespace {

const std::filesystem::path kInputs = TBC_SOURCE_DIR "/tests/cli/inputs";

TEST(Scene, UnknownKeyNamesClosest) {
  try {
    tbc::read_scene(kInputs / "sim_typo.toml");
    FAIL() << "no error";
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean \"nu\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sim_typo.toml:5"), std::string::npos) << e.what();
  }
}

// Every key of every table of the scene, given as a node of the wrong kind, is refused with the
// key, the file:line and the expected form; none is skipped (the check is one rule over the
// schema of each table, so a key added to a table without its kind would not parse at all).
TEST(Scene, EveryKeyOfTheWrongKindIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / ("tbc_test_scene_kinds_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string head = "packing = \"p.h5\"\n[materials.BC]\nE_mu = 1e11\nr_mu = 0.5\n";
  struct Case {
    std::string toml, key, form;
  };
  const std::vector<Case> cases = {
      {"load = 1\n" + head, "load", "[[load]]"},
      {head + "[load]\nset = \"right\"\ntx = 1\n", "load", "[[load]]"},
      {head + "[bc]\nset = \"left\"\ntype = \"fixed\"\n", "bc", "[[bc]]"},
      {head + "[probe]\nname = \"a\"\nx = 0\ny = 0\n", "probe", "[[probe]]"},
      {"effects = \"thermal_expansion\"\n" + head, "effects", "[effects.NAME]"},
      {"temperature = 500\n" + head, "temperature", "[temperature]"},
      {"time = 1\n" + head, "time", "[time]"},
      {"solver = \"explicit\"\n" + head, "solver", "[solver]"},
      {"output = [1.0]\n" + head, "output", "[output]"},
      {"checkpoint = true\n" + head, "checkpoint", "[checkpoint]"},
      {"materials = \"BC\"\npacking = \"p.h5\"\n", "materials", "[materials.NAME]"},
      {"packing = 3\n[materials.BC]\nE_mu = 1e11\nr_mu = 0.5\n", "packing", "a string"},
      {"thickness = \"1\"\n" + head, "thickness", "a number"},
      {"plane = 1\n" + head, "plane", "a string"},
      {"material_tables = [\"a\"]\n" + head, "material_tables", "a string"},
      {"packing = \"p.h5\"\n[materials.BC]\nE_mu = \"1e11\"\nr_mu = 0.5\n", "[materials.BC] E_mu", "a number"},
      {head + "[[bc]]\nset = [\"left\"]\ntype = \"fixed\"\n", "[[bc]] set", "a string"},
      {head + "[[load]]\nset = \"right\"\ntx = \"1e6\"\n", "[[load]] tx", "a number"},
      {head + "[time]\nend = \"1\"\n", "[time] end", "a number"},
      {head + "[time]\nfunction = \"table\"\ntimes = 0\nvalues = [1]\n", "[time] times", "an array of numbers"},
      {head + "[temperature]\nconstant = \"hot\"\n", "[temperature] constant", "a number"},
      {head + "[temperature]\ntimes = [0, 1]\nvalues = [25, \"x\"]\n", "[temperature] values", "an array of numbers"},
      {head + "[solver]\ntolerance = [1e-8]\n", "[solver] tolerance", "a number"},
      {head + "[output]\nbond_fields = \"yes\"\n", "[output] bond_fields", "true or false"},
      {head + "[checkpoint]\nevery_minutes = \"10\"\n", "[checkpoint] every_minutes", "a number"},
      {head + "[[probe]]\nname = \"a\"\nx = \"0\"\ny = 0\n", "[[probe]] x", "a number"},
      {head + "[[probe]]\nname = \"a\"\nx = 0\ny = 0\nfit_interface = 1\n", "[[probe]] fit_interface", "true or false"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto file = dir / ("s" + std::to_string(k) + ".toml");
    std::ofstream(file) << cases[k].toml;
    try {
      tbc::read_scene(file);
      ADD_FAILURE() << "accepted: " << cases[k].toml;
    } catch (const tbc::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(file.string() + ":"), std::string::npos) << m;
      EXPECT_NE(m.find(cases[k].key + ": expected "), std::string::npos) << m;
      EXPECT_NE(m.find(cases[k].form), std::string::npos) << m;
    }
  }
  std::filesystem::remove_all(dir);
}

// [time]: no output time past end (a ramp would go beyond load factor 1), no sine without period,
// max_steps a whole number an int64 holds; an effects scene without [temperature] says on stderr
// that it runs at 25 degC.
TEST(Scene, TimeAndStepLimits) {
  const auto dir = std::filesystem::temp_directory_path() / ("tbc_test_scene_time_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string head = "packing = \"p.h5\"\n[materials.BC]\nE_mu = 1e11\nr_mu = 0.5\n";
  auto error_of = [&](const std::string& text) -> std::string {
    std::ofstream(dir / "s.toml") << text;
    try {
      tbc::read_scene(dir / "s.toml");
    } catch (const tbc::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of(head + "[time]\nend = 1\n[output]\ntimes = [0.5, 5]\n").find("times[1] = 5 s lies past [time] end = 1 s"), std::string::npos);
  EXPECT_NE(error_of(head + "[time]\nfunction = \"ramp\"\n[output]\ntimes = [2]\n").find("load factor 2"), std::string::npos);
  EXPECT_EQ(error_of(head + "[time]\nend = 5\nfunction = \"ramp\"\n[output]\ntimes = [2.5, 5]\n"), "");
  EXPECT_EQ(error_of(head + "[output]\ntimes = [10, 20]\n"), "");  // constant load: no end to pass
  EXPECT_NE(error_of(head + "[time]\nfunction = \"sine\"\n").find("needs period = T [s]"), std::string::npos);
  EXPECT_EQ(error_of(head + "[time]\nfunction = \"sine\"\nperiod = 2\n"), "");
  for (const char* v : {"1e300", "-3", "2.5", "0"})
    EXPECT_NE(error_of(head + "[solver]\nmax_steps = " + std::string(v) + "\n").find("[solver] max_steps: expected a whole number >= 1"),
              std::string::npos) << v;
  std::ofstream(dir / "s.toml") << "material_tables = \"m.toml\"\n" << head << "[effects.thermal_expansion]\n";
  testing::internal::CaptureStderr();
  tbc::read_scene(dir / "s.toml");
  EXPECT_NE(testing::internal::GetCapturedStderr().find("[effects] without [temperature]: the run holds 25 degC"), std::string::npos);
  std::ofstream(dir / "s.toml") << "material_tables = \"m.toml\"\n" << head << "[effects.thermal_expansion]\n[temperature]\nconstant = 500\n";
  testing::internal::CaptureStderr();
  tbc::read_scene(dir / "s.toml");
  EXPECT_EQ(testing::internal::GetCapturedStderr().find("warning"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// One rule per quantity: nu and E of a scene's [materials] and of a material table are judged by
// the same function (property_value_problem), so a value one refuses the other refuses too.
TEST(Scene, MaterialValuesFollowTheMaterialTablesRule) {
  const auto dir = std::filesystem::temp_directory_path() / ("tbc_test_scene_nu_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* nu : {"0.5", "-1", "0.7"}) {
    std::ofstream(dir / "m.toml") << "units = \"si\"\n[layers.BC]\nE = 1e11\nnu = " << nu << "\nalpha = 1e-5\n";
    std::ofstream(dir / "s.toml") << "packing = \"p.h5\"\ncalibration = \"c.json\"\n[materials.BC]\nE = 1e11\nnu = " << nu << "\n";
    std::string table, scene;
    try {
      tbc::read_material_set(dir / "m.toml");
    } catch (const tbc::InputError& e) {
      table = e.what();
    }
    try {
      tbc::read_scene(dir / "s.toml");
    } catch (const tbc::InputError& e) {
      scene = e.what();
    }
    const std::string rule = tbc::property_value_problem(tbc::Property::kNu, std::stod(nu));
    ASSERT_FALSE(rule.empty()) << nu;
    EXPECT_NE(table.find("nu = " + std::string(nu) + ": " + rule), std::string::npos) << table;
    EXPECT_NE(scene.find("[materials.BC] nu: = " + std::string(nu) + ": " + rule), std::string::npos) << scene;
  }
  EXPECT_EQ(tbc::property_value_problem(tbc::Property::kNu, 0.4999), "");
  EXPECT_NE(tbc::property_value_problem(tbc::Property::kE, 0), "");
  std::filesystem::remove_all(dir);
}

// stress_volume: Omega_i of Zhou's stress (tbc/lattice/stress.hpp). It changes the stresses of
// the frames, not the displacements; a value outside the choices is an error naming the closest.
TEST(Scene, StressVolumeKey) {
  const auto dir = std::filesystem::temp_directory_path() / "tbc_test_scene_volume";
  std::filesystem::create_directories(dir);
  for (const char* f : {"sim_packing.h5", "sim_calibration.json"})
    std::filesystem::copy_file(kInputs / f, dir / f, std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(kInputs / "sim_good.toml");
  const std::string base((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "paper.toml") << base;
  std::ofstream(dir / "cells.toml") << "stress_volume = \"laguerre\"\n" << base;
  std::ofstream(dir / "typo.toml") << "stress_volume = \"laguere\"\n" << base;
  const tbc::Scene cells = tbc::read_scene(dir / "cells.toml");
  EXPECT_EQ(cells.particle_volume, tbc::ParticleVolume::kLaguerreCell);
  EXPECT_EQ(tbc::read_scene(dir / "paper.toml").particle_volume, tbc::ParticleVolume::kPackingFraction);
  try {
    tbc::read_scene(dir / "typo.toml");
    FAIL() << "no error";
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean \"laguerre\""), std::string::npos) << e.what();
  }
  tbc::run_scene(tbc::read_scene(dir / "paper.toml"), dir / "paper.h5");
  tbc::run_scene(cells, dir / "cells.h5");
  auto hp = tbc::h5::File::open_read(dir / "paper.h5");
  auto hc = tbc::h5::File::open_read(dir / "cells.h5");
  EXPECT_EQ(hp.read<double>("/frames/0/ux"), hc.read<double>("/frames/0/ux"));
  EXPECT_NE(hp.read<double>("/frames/0/sxx"), hc.read<double>("/frames/0/sxx"));
}

// stress_volume = "laguerre_load_centres": the cells of the particles of the loaded side (right)
// and of the supported sides (left, bottom: symmetry) end at their centres, so they lose area
// (most a fifth or more of their cell); the free top side and the interior keep their Laguerre cells exactly.
TEST(Scene, StressVolumeLoadCentres) {
  const auto dir = std::filesystem::temp_directory_path() / "tbc_test_scene_load_centres";
  std::filesystem::create_directories(dir);
  for (const char* f : {"sim_packing.h5", "sim_calibration.json"})
    std::filesystem::copy_file(kInputs / f, dir / f, std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(kInputs / "sim_good.toml");
  const std::string base((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "cells.toml") << "stress_volume = \"laguerre\"\n" << base;
  std::ofstream(dir / "centres.toml") << "stress_volume = \"laguerre_load_centres\"\n" << base;
  const tbc::Scene cells = tbc::read_scene(dir / "cells.toml"), centres = tbc::read_scene(dir / "centres.toml");
  EXPECT_TRUE(centres.cells_end_at_load_centres);
  EXPECT_FALSE(cells.cells_end_at_load_centres);
  EXPECT_EQ(centres.particle_volume, tbc::ParticleVolume::kLaguerreCell);
  const tbc::Lattice lat = tbc::scene_lattice(centres, tbc::read_packing(centres.packing));
  const auto a_cells = tbc::zhou_areas(cells, lat), a_centres = tbc::zhou_areas(centres, lat);
  std::vector<bool> on_side(lat.particles(), false);
  for (const char* side : {"left", "right", "bottom"})
    for (auto p : tbc::resolve_set(lat, side)) on_side[std::size_t(p)] = true;
  std::size_t smaller = 0, sides = 0;
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    if (!on_side[p]) {
      ASSERT_EQ(a_centres[p], a_cells[p]) << "particle " << p << " is on no loaded or supported side";
      continue;
    }
    ++sides;
    EXPECT_LE(a_centres[p], a_cells[p] * (1 + 1e-12)) << "particle " << p;
    smaller += a_centres[p] < 0.8 * a_cells[p];
  }
  // Most lose a fifth or more; a particle whose centre is within a fraction of its radius of the
  // box edge loses little (its cell ended near its centre already).
  EXPECT_GT(sides, 10u);
  EXPECT_GT(smaller, 3 * sides / 4);
  tbc::run_scene(centres, dir / "centres.h5");  // and a scene runs with them
  EXPECT_TRUE(std::filesystem::exists(dir / "centres.h5"));
}

TEST(Scene, ImplicitAndExplicitRunsAgree) {
  const auto dir = std::filesystem::temp_directory_path() / "tbc_test_scene";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kInputs / "sim_packing.h5", dir / "sim_packing.h5",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(kInputs / "sim_calibration.json", dir / "sim_calibration.json",
                             std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(kInputs / "sim_good.toml");
  const std::string base((std::istreambuf_iterator<char>(in)), {});
  {
    std::ofstream(dir / "imp.toml") << base << "[output]\ntimes = [0.5, 1.0]\n[time]\nfunction = \"ramp\"\n"
                                    << "[[probe]]\nname = \"P1\"\nx = 2.5e-6\ny = 2.5e-6\n";
    std::ofstream(dir / "exp.toml") << base << "[output]\ntimes = [0.5, 1.0]\n[time]\nfunction = \"ramp\"\n"
                                    << "[solver]\ntype = \"explicit\"\ntolerance = 1e-9\n";
  }
  const auto js = tbc::run_scene(tbc::read_scene(dir / "imp.toml"), dir / "imp.h5");
  const auto je = tbc::run_scene(tbc::read_scene(dir / "exp.toml"), dir / "exp.h5");
  for (const char* k : {"particles", "bonds", "solver", "steps", "seconds"}) EXPECT_TRUE(js.contains(k)) << k;
  auto hi = tbc::h5::File::open_read(dir / "imp.h5");
  auto he = tbc::h5::File::open_read(dir / "exp.h5");
  EXPECT_NEAR(hi.read_double("/frames/0", "load_factor"), 0.5, 1e-15);  // ramp at t = 0.5 of 1
  for (const char* d : {"ux", "uy", "theta", "sxx", "syy", "sxy", "von_mises"})
    EXPECT_TRUE(hi.has(std::string("/frames/1/") + d)) << d;
  EXPECT_EQ(hi.read<double>("/probes/P1/ux").size(), 2u);
  const auto ui = hi.read<double>("/frames/1/ux"), ue = he.read<double>("/frames/1/ux");
  double num = 0, den = 0;
  for (std::size_t p = 0; p < ui.size(); ++p) num += (ui[p] - ue[p]) * (ui[p] - ue[p]), den += ui[p] * ui[p];
  EXPECT_LT(std::sqrt(num / den), 1e-4);  // issue 3: explicit and implicit within 1e-4 (L2)
  // half the load gives half the displacement (linear, ramp)
  const auto uh = hi.read<double>("/frames/0/ux");
  EXPECT_NEAR(uh[7], 0.5 * ui[7], 1e-9 * std::abs(ui[7]) + 1e-30);
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {
// [temperature] cycles = N repeats the preset or a table (docs/thermal_cycles.md); a constant, a
// non-integer count and an open table (a jump between cycles) are refused naming the key.
TEST(Scene, TemperatureCycles) {
  const auto dir = std::filesystem::temp_directory_path() / "tbc_test_scene_cycles";
  std::filesystem::create_directories(dir);
  for (const char* f : {"sim_packing.h5", "sim_calibration.json"})
    std::filesystem::copy_file(kInputs / f, dir / f, std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(kInputs / "sim_good.toml");
  const std::string base((std::istreambuf_iterator<char>(in)), {});
  auto scene = [&](const std::string& name, const std::string& temperature) {
    std::ofstream(dir / name) << base << "\n[temperature]\n" << temperature;
    return dir / name;
  };
  const tbc::Scene preset = tbc::read_scene(scene("preset.toml", "preset = \"reference_cycle\"\ncycles = 20\n"));
  EXPECT_EQ(preset.temperature.kind, "preset");
  EXPECT_EQ(preset.temperature.cycles, 20);
  const tbc::Scene table = tbc::read_scene(scene("table.toml", "times = [0, 300, 900, 1200]\nvalues = [25, 1100, 1100, 25]\ncycles = 3\n"));
  EXPECT_EQ(table.temperature.cycles, 3);
  EXPECT_EQ(tbc::read_scene(scene("one.toml", "preset = \"reference_cycle\"\n")).temperature.cycles, 1);
  auto refused = [&](const std::string& name, const std::string& t, const std::string& what) {
    try {
      tbc::read_scene(scene(name, t));
      ADD_FAILURE() << name << ": no error";
    } catch (const tbc::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  refused("half.toml", "preset = \"reference_cycle\"\ncycles = 2.5\n", "whole number");
  refused("zero.toml", "preset = \"reference_cycle\"\ncycles = 0\n", "cycles");
  refused("constant.toml", "constant = 1100\ncycles = 2\n", "not a constant");
  refused("open.toml", "times = [0, 300]\nvalues = [25, 1100]\ncycles = 2\n", "starting temperature");
}
}  // namespace
