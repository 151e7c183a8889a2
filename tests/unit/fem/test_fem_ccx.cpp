// The deck writer, and tiny CalculiX runs of it when ccx is installed (skipped otherwise; CI
// installs it through scripts/install-deps.sh): free thermal expansion of a single material (zero
// stress, expansion alpha dT), a flat trilayer against its exact solution (plane stress and plane
// strain), and a short creep dwell that relaxes the bond-coat stress.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "tbc/fem/ccx_dat.hpp"
#include "tbc/fem/deck_writer.hpp"
#include "tbc/materials/material_file.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kPaper = std::string(TBC_SOURCE_DIR) + "/data/materials/tbc_paper.toml";

/// One material (the paper's BC) on all three layers.
tbc::MaterialSet single_material() {
  std::string layer = R"(E = { T = [25, 400, 800], value = [183, 152, 109] }
nu = 0.3
alpha = { T = [100, 200, 400, 800, 900], value = [10.34, 11.3, 12.5, 14.3, 16.0] }
)";
  return tbc::parse_material_set("units = \"paper\"\n[layers.BC]\n" + layer + "[layers.TGO]\n" + layer + "[layers.TC]\n" + layer,
                                 "single.toml");
}

bool have_ccx() { return std::system("command -v ccx > /dev/null 2>&1") == 0; }

/// Writes the deck into a fresh temporary folder, runs ccx on one thread, returns the parsed .dat.
tbc::fem::CcxDat run_ccx(const std::string& deck, const std::string& tag) {
  std::mt19937_64 rng(std::random_device{}());
  const fs::path dir = fs::temp_directory_path() / ("tbc_fem_" + tag + "_" + std::to_string(rng() % 1000000000));
  fs::create_directories(dir);
  std::ofstream(dir / "cell.inp") << deck;
  const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 ccx cell > log.ccx 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream log(dir / "log.ccx");
  std::stringstream ss;
  ss << log.rdbuf();
  EXPECT_EQ(rc, 0) << ss.str();
  EXPECT_NE(ss.str().find("Job finished"), std::string::npos) << ss.str();
  EXPECT_EQ(ss.str().find("ERROR"), std::string::npos) << ss.str();
  auto dat = tbc::fem::read_ccx_dat((dir / "cell.dat").string());
  if (!std::getenv("TBC_FEM_KEEP")) fs::remove_all(dir);  // set TBC_FEM_KEEP=1 to look at a run
  return dat;
}

tbc::fem::DeckOptions short_cycle(bool creep, double dwell) {
  tbc::fem::DeckOptions o;
  o.creep = creep;
  o.cycle.dwell_time = dwell;
  o.element_size = 2e-6;
  o.probes = tbc::fem::reference_probes();
  return o;
}

TEST(FemDeck, CardsAndUnits) {
  const auto g = tbc::fem::reference_cell_geometry();
  const auto mesh = tbc::fem::build_cell_mesh(g, 1e-6, tbc::fem::ElementKind::kQuad8Reduced);
  auto opt = short_cycle(true, 36000);
  opt.element_size = 1e-6;
  const std::string deck = tbc::fem::write_calculix_deck(g, mesh, tbc::read_material_set(kPaper), opt);
  EXPECT_NE(deck.find("*ELEMENT, TYPE=CPS8R, ELSET=BC"), std::string::npos);
  EXPECT_NE(deck.find("*EXPANSION, ZERO=2.500000000e+01"), std::string::npos);
  // E of the BC at 25 degC in MPa (deck units), alpha in 1/K.
  EXPECT_NE(deck.find("1.830000000e+05, 3.000000000e-01, 2.500000000e+01"), std::string::npos);
  EXPECT_NE(deck.find("5.100000000e-06, 2.500000000e+01"), std::string::npos);
  // Norton A in s^-1 MPa^-n: 1.11e-7 from 700 degC, 1e-20 of that below.
  EXPECT_NE(deck.find("*CREEP, LAW=NORTON\n1.110000000e-27, 1.000000000e+00, 0., 2.500000000e+01\n"
                      "1.110000000e-27, 1.000000000e+00, 0., 6.999990000e+02\n1.110000000e-07, 1.000000000e+00, 0., 7.000000000e+02"),
            std::string::npos);
  EXPECT_NE(deck.find("0., 2.500000000e+01, 3.000000000e+02, 1.100000000e+03, 3.630000000e+04, 1.100000000e+03, 3.660000000e+04, 2.500000000e+01"),
            std::string::npos);  // the amplitude: A, C, D
  // One equation per right-edge node but the reference one.
  std::size_t eq = 0;
  for (auto p = deck.find("*EQUATION"); p != std::string::npos; p = deck.find("*EQUATION", p + 1)) ++eq;
  EXPECT_EQ(eq, mesh.right.size() - 1);
  const auto model = tbc::fem::read_deck_model(deck);
  ASSERT_TRUE(model.is_object());
  EXPECT_EQ(model["element"], "CPS8R");
  EXPECT_EQ(model["creep"], true);
  EXPECT_EQ(model["tgo_growth"], false);
  // Plane strain switches the element family; --no-creep drops the creep cards.
  opt.plane_strain = true;
  opt.creep = false;
  const std::string d2 = tbc::fem::write_calculix_deck(g, mesh, tbc::read_material_set(kPaper), opt);
  EXPECT_NE(d2.find("TYPE=CPE8R"), std::string::npos);
  EXPECT_EQ(d2.find("*CREEP"), std::string::npos);
  EXPECT_EQ(d2.find("*VISCO"), std::string::npos);
}

TEST(FemCcx, FreeExpansionOfOneMaterial) {
  if (!have_ccx()) GTEST_SKIP() << "ccx (CalculiX, Debian package calculix-ccx) not found; scripts/install-deps.sh installs it";
  const auto g = tbc::fem::reference_cell_geometry();
  const auto mesh = tbc::fem::build_cell_mesh(g, 2e-6, tbc::fem::ElementKind::kQuad8Reduced);
  const auto mats = single_material();
  const auto dat = run_ccx(tbc::fem::write_calculix_deck(g, mesh, mats, short_cycle(false, 0)), "free");
  const auto& bc = mats.by_name("BC");
  // Displacements of the monitor nodes (bottom-right, top-left, top-right) at each output time:
  // ux = alpha(T) (T - 25) W, uy = alpha(T) (T - 25) H. Tolerance 1e-6 relative: the .dat prints
  // 7 significant digits (rounding 5e-7).
  const auto u = dat.find("U", "MONITOR");
  ASSERT_EQ(u.size(), 20u);  // 10 heating + 10 cooling output times
  for (const auto* b : u) {
    const double T = b->time <= 300 ? 25 + 1075 * b->time / 300 : 1100 - 1075 * (b->time - 300) / 300;
    const double eps = bc.thermal_strain(T);
    if (eps == 0) continue;
    for (const auto& r : b->rows) {
      const double ux = r[1] * tbc::fem::kDeckLengthUnit, uy = r[2] * tbc::fem::kDeckLengthUnit;
      if (int(r[0]) != mesh.corner_top_left) EXPECT_NEAR(ux, eps * g.width, std::abs(eps * g.width) * 1e-6) << "t = " << b->time;
      if (int(r[0]) != mesh.corner_bottom_right) EXPECT_NEAR(uy, eps * g.height, std::abs(eps * g.height) * 1e-6) << "t = " << b->time;
    }
  }
  // Zero stress everywhere at the probes: below 1e-6 of E alpha dT at the hottest point.
  const double scale = bc.E(1100) * bc.thermal_strain(1100);
  for (const auto& h : tbc::fem::probe_histories(dat, tbc::fem::reference_probes()))
    for (std::size_t k = 0; k < h.time.size(); ++k) {
      EXPECT_LT(std::abs(h.sxx[k]), 1e-6 * scale) << h.probe.name << " t = " << h.time[k];
      EXPECT_LT(std::abs(h.syy[k]), 1e-6 * scale) << h.probe.name;
      EXPECT_LT(std::abs(h.sxy[k]), 1e-6 * scale) << h.probe.name;
    }
}

TEST(FemCcx, FlatTrilayerMatchesTheExactSolution) {
  if (!have_ccx()) GTEST_SKIP() << "ccx (CalculiX, Debian package calculix-ccx) not found; scripts/install-deps.sh installs it";
  auto g = tbc::fem::reference_cell_geometry();
  for (auto& c : g.curves) c.amplitude = 0;  // flat interfaces at 16 and 21 um
  const auto mesh = tbc::fem::build_cell_mesh(g, 2e-6, tbc::fem::ElementKind::kQuad8Reduced);
  const auto mats = tbc::read_material_set(kPaper);
  const std::vector<const tbc::MaterialTable*> layers = {&mats.by_label(1), &mats.by_label(2), &mats.by_label(3)};
  for (bool strain : {false, true}) {
    auto opt = short_cycle(false, 0);
    opt.plane_strain = strain;
    const auto hist = tbc::fem::probe_histories(run_ccx(tbc::fem::write_calculix_deck(g, mesh, mats, opt), "flat"), opt.probes);
    for (const auto& h : hist) {
      const std::size_t k = g.layer_at(h.probe.x, h.probe.y);
      for (std::size_t i = 0; i < h.time.size(); ++i) {
        if (std::abs(h.time[i] - 300) > 1e-9 && std::abs(h.time[i] - 150) > 1e-9) continue;
        const double T = 25 + 1075 * h.time[i] / 300;
        const auto s = tbc::fem::flat_multilayer_stress(layers, {16e-6, 5e-6, 15e-6}, T, strain);
        // The uniform state is in the finite-element space, so only the .dat's 7 digits separate
        // the two: 1e-5 relative allows the fit's amplification of that rounding (x3) with margin.
        EXPECT_NEAR(h.sxx[i], s[k], std::abs(s[k]) * 1e-5) << h.probe.name << (strain ? " plane strain" : " plane stress");
        EXPECT_LT(std::abs(h.syy[i]), 1e-5 * std::abs(s[1])) << h.probe.name;
        EXPECT_LT(std::abs(h.sxy[i]), 1e-5 * std::abs(s[1])) << h.probe.name;
      }
    }
  }
}

TEST(FemCcx, CreepDwellRelaxesTheBondCoat) {
  if (!have_ccx()) GTEST_SKIP() << "ccx (CalculiX, Debian package calculix-ccx) not found; scripts/install-deps.sh installs it";
  const auto g = tbc::fem::reference_cell_geometry();
  const auto mesh = tbc::fem::build_cell_mesh(g, 3e-6, tbc::fem::ElementKind::kQuad8Reduced);
  auto opt = short_cycle(true, 600);
  opt.element_size = 3e-6;
  opt.cetol = 1e-4;
  opt.ramp_increment = 30;
  opt.probes = {tbc::fem::reference_probes()[1]};  // P2, BC valley
  const auto dat = run_ccx(tbc::fem::write_calculix_deck(g, mesh, tbc::read_material_set(kPaper), opt), "creep");
  const auto h = tbc::fem::probe_histories(dat, opt.probes);
  const auto j = tbc::fem::probes_to_json(h, opt.cycle.points());
  const double a = j["P2"]["A"]["von_mises"], c = j["P2"]["C"]["von_mises"];
  // BC relaxation time 1 / (E B) ~ 80 s at 1100 degC: a 600 s dwell must take von Mises well below
  // half its value at A (n = 1 relaxes towards zero); and it was stressed at all (> 10 MPa).
  EXPECT_GT(a, 10e6);
  EXPECT_LT(c, 0.5 * a);
}

}  // namespace
