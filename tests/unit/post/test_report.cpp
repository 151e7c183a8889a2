// post report (issue 7) on a tiny synthetic results file: probe values and counts at A..D from the
// probe series, per-layer sigma_xx extremes and their locations from the frames (in the frame's
// labels), null with a note where a probe's set is empty, stage times, FEM differences.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "post_test_util.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/post/report.hpp"

namespace {
using namespace tbc::post::test;
using nlohmann::json;

const std::vector<double> kTimes = {0, 300, 18300, 36300, 36600};

// A 4 x 3 grid (rows: BC, TGO, TC); sxx = (1 + k) * (i + 1) MPa for particle i at frame k, except
// that particle 5 (TGO row) carries -50 MPa at frame 4; at frame 3 the TC particle 8 turns to TGO.
// Probe P1 averages over 3 particles (count 3, mean -2 (k + 1) MPa, scatter 0.5 MPa); P5 (TC)
// has count 0 at D.
std::filesystem::path tiny_cycle() {
  const auto path = scratch("report_cycle.h5");
  const tbc::ResultsParticles p = grid_particles(4, 3);
  tbc::ResultsWriter w(path, p, 1.0, {{"solver", "implicit"}});
  tbc::ProbeSeries p1{"P1", 1, 1e-6, 0.5e-6, {}}, p5{"P5", 9, 1e-6, 2.5e-6, {}};
  p1.radius = p5.radius = 2.5e-7;
  p1.layer = 1, p5.layer = 3;
  for (std::size_t k = 0; k < kTimes.size(); ++k) {
    const double s = 1.0 + double(k);
    std::map<std::string, std::vector<double>> f;
    for (const char* name : {"ux", "uy", "theta", "syy", "sxy"}) f[name].assign(p.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) f["sxx"].push_back(s * double(i + 1) * 1e6);
    if (k == 4) f["sxx"][5] = -50e6;
    for (double v : f["sxx"]) f["von_mises"].push_back(std::abs(v));
    std::vector<std::uint8_t> layer;
    if (k >= 3) {
      layer = p.layer;
      layer[8] = 2;
    }
    w.write_frame({kTimes[k], 0.0, k == 0 ? 25.0 : 1100.0}, f, layer);
    p1.series["time"].push_back(kTimes[k]);
    p5.series["time"].push_back(kTimes[k]);
    const double c5 = k == 4 ? 0.0 : 2.0;
    p1.series["count"].push_back(3), p5.series["count"].push_back(c5);
    for (auto* pr : {&p1, &p5})
      for (const char* name : {"ux", "uy", "syy", "sxy"}) pr->series[name].push_back(0.0), pr->series[std::string("scatter_") + name].push_back(0.0);
    p1.series["sxx"].push_back(-2e6 * s), p1.series["scatter_sxx"].push_back(0.5e6);
    p1.series["von_mises"].push_back(2e6 * s), p1.series["scatter_von_mises"].push_back(0.5e6);
    p1.series["szz"].push_back(3e6 * s), p1.series["scatter_szz"].push_back(0.25e6);  // as in plane strain
    p5.series["sxx"].push_back(c5 ? 1e6 : 0.0), p5.series["scatter_sxx"].push_back(0.0);
    p5.series["von_mises"].push_back(c5 ? 1e6 : 0.0), p5.series["scatter_von_mises"].push_back(0.0);
  }
  w.write_probe(p1);
  w.write_probe(p5);
  w.commit();
  return path;
}

std::filesystem::path write_json(const std::string& name, const json& j) {
  const auto p = scratch(name);
  std::ofstream(p) << j.dump();
  return p;
}

TEST(Report, ProbesLayersStagesAndFem) {
  const tbc::ResultsFile r(tiny_cycle());
  tbc::post::ReportOptions o;
  o.stages = {{"pack", write_json("pack.json", {{"seconds", 1.5}, {"particles", 12}})},
              {"simulate", write_json("simulate.json", {{"seconds", 10.0}, {"creep_steps", 7}, {"time_steps", {{"end", {1, 2}}}}})}};
  json fem = {{"format", "tbc-fem-probes"}, {"model", {{"element_size", 5e-7}, {"plane", "stress"}, {"creep", true}, {"tgo_growth", false}}},
              {"probes", {{"P1", {{"A", {{"sigma_xx", -3e6}, {"sigma_yy", 0.0}, {"sigma_xy", 0.0}, {"von_mises", 3e6}, {"sigma_zz", 0.0}}}}}}}};
  o.fem_probes = write_json("fem.json", fem);
  o.edge_margin = 0.6e-6;
  o.run = {{"name", "tiny"}, {"effects", {"thermal_expansion", "tgo_growth"}}};
  const json j = tbc::post::report_json(r, o);
  EXPECT_EQ(j["format"], "tbc-report");
  // Probes at A..D (frames 1..4).
  const json& a = j["probes"]["P1"]["A"];
  EXPECT_DOUBLE_EQ(a["sigma_xx"].get<double>(), -4e6);  // frame 1: s = 2
  EXPECT_EQ(a["count"], 3);
  EXPECT_DOUBLE_EQ(a["scatter"]["sigma_xx"].get<double>(), 0.5e6);
  EXPECT_DOUBLE_EQ(j["probes"]["P1"]["D"]["von_mises"].get<double>(), 10e6);
  EXPECT_DOUBLE_EQ(a["sigma_zz"].get<double>(), 6e6);  // given where the run has szz (plane strain)
  EXPECT_DOUBLE_EQ(a["scatter"]["sigma_zz"].get<double>(), 0.25e6);
  EXPECT_FALSE(j["probes"]["P5"]["A"].contains("sigma_zz"));
  EXPECT_EQ(j["probes"]["P1"]["layer"], "BC");
  EXPECT_DOUBLE_EQ(j["probes"]["P1"]["radius"].get<double>(), 2.5e-7);
  // P5 empty at D: null and a note.
  const json& d5 = j["probes"]["P5"]["D"];
  EXPECT_EQ(d5["count"], 0);
  EXPECT_TRUE(d5["sigma_xx"].is_null());
  EXPECT_TRUE(d5["scatter"]["sigma_xx"].is_null());
  EXPECT_NE(d5["note"].get<std::string>().find("no TC particle within 0.25 um"), std::string::npos) << d5["note"];
  EXPECT_DOUBLE_EQ(j["probes"]["P5"]["C"]["sigma_xx"].get<double>(), 1e6);
  // Layers: BC = particles 0..3, TGO 4..7 (+ 8 from frame 3), TC 8..11 (9..11 from frame 3).
  const json& bc_a = j["layers"]["BC"]["A"];
  EXPECT_EQ(bc_a["count"], 4);
  EXPECT_DOUBLE_EQ(bc_a["sigma_xx_min"].get<double>(), 2e6);
  EXPECT_DOUBLE_EQ(bc_a["sigma_xx_max"].get<double>(), 8e6);
  EXPECT_DOUBLE_EQ(bc_a["sigma_xx_max_at"]["x"].get<double>(), 3.5e-6);
  EXPECT_DOUBLE_EQ(bc_a["sigma_xx_max_at"]["y"].get<double>(), 0.5e-6);
  EXPECT_DOUBLE_EQ(bc_a["sigma_xx_mean"].get<double>(), 5e6);
  const json& tgo_d = j["layers"]["TGO"]["D"];  // frame 4, s = 5: TGO 4..8, particle 5 at -50 MPa
  EXPECT_EQ(tgo_d["count"], 5);
  EXPECT_DOUBLE_EQ(tgo_d["sigma_xx_min"].get<double>(), -50e6);
  EXPECT_DOUBLE_EQ(tgo_d["sigma_xx_min_at"]["x"].get<double>(), 1.5e-6);
  EXPECT_DOUBLE_EQ(tgo_d["sigma_xx_max"].get<double>(), 45e6);  // particle 8, now TGO
  EXPECT_EQ(j["layers"]["TC"]["C"]["count"], 3);
  // Interior (margin 0.6 um from the left, right and bottom edges): x = 1.5, 2.5 um, y >= 1.5 um.
  EXPECT_EQ(j["layers"]["BC"]["A"]["interior"]["count"], 0);
  EXPECT_TRUE(j["layers"]["BC"]["A"]["interior"]["sigma_xx_min"].is_null());
  const json& tgo_in = j["layers"]["TGO"]["D"]["interior"];
  EXPECT_EQ(tgo_in["count"], 2);
  EXPECT_DOUBLE_EQ(tgo_in["sigma_xx_min"].get<double>(), -50e6);
  EXPECT_DOUBLE_EQ(tgo_in["sigma_xx_max"].get<double>(), 35e6);
  EXPECT_DOUBLE_EQ(tgo_in["edge_margin"].get<double>(), 0.6e-6);
  EXPECT_DOUBLE_EQ(j["layers"]["TC"]["B"]["sigma_xx_min"].get<double>(), 27e6);  // frame 2, s = 3, particle 8
  // Stages.
  EXPECT_DOUBLE_EQ(j["stages"]["pack"]["seconds"].get<double>(), 1.5);
  EXPECT_EQ(j["stages"]["simulate"]["creep_steps"], 7);
  EXPECT_FALSE(j["stages"]["simulate"].contains("time_steps"));  // arrays are not copied
  EXPECT_DOUBLE_EQ(j["stages"]["total_seconds"].get<double>(), 11.5);
  // Paper beside ours: the A minimum over BC and TGO is the BC's 2 MPa (TGO 10..16 MPa).
  ASSERT_TRUE(j["comparison"].is_array());
  EXPECT_DOUBLE_EQ(j["comparison"][0]["paper"].get<double>(), -181e6);
  EXPECT_DOUBLE_EQ(j["comparison"][0]["ours"].get<double>(), 2e6);
  // FEM: ours - FEM.
  EXPECT_DOUBLE_EQ(j["fem"]["probes"]["P1"]["A"]["fem"]["sigma_xx"].get<double>(), -3e6);
  EXPECT_DOUBLE_EQ(j["fem"]["probes"]["P1"]["A"]["diff"]["sigma_xx"].get<double>(), -1e6);
  bool growth_note = false;
  for (const auto& n : j["notes"]) growth_note = growth_note || n.get<std::string>().find("no-growth variant") != std::string::npos;
  EXPECT_TRUE(growth_note);
  // Both files, the Markdown with the tables.
  const auto jp = scratch("report.json"), mp = scratch("report.md");
  tbc::post::write_report(jp, mp, j);
  std::ifstream in(mp);
  const std::string md((std::istreambuf_iterator<char>(in)), {});
  for (const char* s : {"## Probes", "| P1 | BC |", "-4.0 / 0 / 0 / 4.0 (szz 6.0) (n = 3, +-0.5)", "null (no disc, n = 0)", "| BC | A | 4 | 2.0 |",
                        "-181", "## Beside the finite-element reference", "| total | 11.5 |"})
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n" << md;
  std::ifstream jin(jp);
  EXPECT_EQ(json::parse(jin)["probes"]["P1"]["A"]["count"], 3);
}

TEST(Report, FemWorstDifferencePerPointAgainstTheFemScale) {
  // P1 reads sigma_xx = -2 (k + 1) MPa at frame k (A: -4, B: -6, D: -10 MPa). FEM: A -3 / 1 MPa, B
  // -0.1 MPa (relaxed), D -12 / 20 MPa. The largest |diff| over sigma_xx, sigma_yy against the FEM's
  // largest |value| at the point; B is judged against A's scale, not its own near-zero one.
  const tbc::ResultsFile r(tiny_cycle());
  tbc::post::ReportOptions o;
  json fem = {{"format", "tbc-fem-probes"}, {"model", {{"element_size", 5e-7}, {"creep", true}, {"tgo_growth", false}}},
              {"probes", {{"P1", {{"A", {{"sigma_xx", -3e6}, {"sigma_yy", 1e6}, {"sigma_xy", 0.0}, {"von_mises", 3e6}}},
                                  {"B", {{"sigma_xx", -0.1e6}, {"sigma_yy", 0.0}, {"sigma_xy", 0.0}, {"von_mises", 0.1e6}}},
                                  {"D", {{"sigma_xx", -12e6}, {"sigma_yy", 20e6}, {"sigma_xy", 0.0}, {"von_mises", 30e6}}}}}}}};
  o.fem_probes = write_json("fem_worst.json", fem);
  const json w = tbc::post::report_json(r, o)["fem"]["worst"];
  EXPECT_DOUBLE_EQ(w["A"]["largest_diff"].get<double>(), 1e6);  // sxx -4 vs -3 and syy 0 vs 1: both 1
  EXPECT_DOUBLE_EQ(w["A"]["fem_scale"].get<double>(), 3e6);
  EXPECT_NEAR(w["A"]["ratio"].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(w["B"]["largest_diff"].get<double>(), 5.9e6);
  EXPECT_EQ(w["B"]["scale_from"], "A");
  EXPECT_NEAR(w["B"]["ratio"].get<double>(), 5.9 / 3.0, 1e-12);
  EXPECT_EQ(w["D"]["at"], "P1 sigma_yy");  // syy 0 vs 20
  EXPECT_DOUBLE_EQ(w["D"]["fem_scale"].get<double>(), 20e6);
  EXPECT_NEAR(w["D"]["ratio"].get<double>(), 1.0, 1e-12);
  EXPECT_FALSE(w.contains("C"));  // no FEM value at C
}

TEST(Report, RecoveredProbeValuesWithStandardErrorsAndTheDiscMean) {
  // A probe whose series are recovered values (fit_count, se_<c>) with the disc means beside
  // (mean_<c>): the report's values are the recovered ones, with their standard errors; the disc
  // mean and its von Mises beside; a frame without fitted particles is null even where the disc
  // has particles.
  const auto path = scratch("report_recovered.h5");
  const tbc::ResultsParticles p = grid_particles(4, 3);
  tbc::ResultsWriter w(path, p, 1.0, {{"solver", "implicit"}});
  tbc::ProbeSeries q{"P2", 1, 1e-6, 0.5e-6, {}};
  q.radius = 2.5e-7, q.layer = 1, q.fit_radius = 7.5e-7, q.fit = "quadratic";
  for (std::size_t k = 0; k < kTimes.size(); ++k) {
    std::map<std::string, std::vector<double>> f;
    for (const char* name : {"ux", "uy", "theta", "sxx", "syy", "sxy", "von_mises"}) f[name].assign(p.size(), 0.0);
    w.write_frame({kTimes[k], 0.0, 1100.0}, f);
    q.series["time"].push_back(kTimes[k]);
    q.series["count"].push_back(3);
    q.series["fit_count"].push_back(k == 4 ? 0 : 40);
    for (const char* name : {"ux", "uy"}) q.series[name].push_back(0.0);
    q.series["sxx"].push_back(-5e6), q.series["syy"].push_back(3e6), q.series["sxy"].push_back(0.0);
    q.series["se_sxx"].push_back(0.4e6), q.series["se_syy"].push_back(0.3e6), q.series["se_sxy"].push_back(0.1e6);
    q.series["mean_sxx"].push_back(-6e6), q.series["mean_syy"].push_back(2e6), q.series["mean_sxy"].push_back(0.0);
    for (const char* name : {"sxx", "syy", "sxy", "von_mises"}) q.series[std::string("scatter_") + name].push_back(1e6);
    q.series["von_mises"].push_back(7e6);
  }
  w.write_probe(q);
  w.commit();
  const tbc::ResultsFile r(path);
  tbc::post::ReportOptions o;
  const json j = tbc::post::report_json(r, o);
  const json& a = j["probes"]["P2"]["A"];
  EXPECT_DOUBLE_EQ(a["sigma_xx"].get<double>(), -5e6);
  EXPECT_DOUBLE_EQ(a["standard_error"]["sigma_xx"].get<double>(), 0.4e6);
  EXPECT_DOUBLE_EQ(a["disc_mean"]["sigma_xx"].get<double>(), -6e6);
  EXPECT_NEAR(a["disc_mean"]["von_mises"].get<double>(), std::sqrt(36.0 + 12.0 + 4.0) * 1e6, 1e-6);  // of (-6, 2, 0) MPa
  EXPECT_EQ(a["fit_count"], 40);
  EXPECT_EQ(j["probes"]["P2"]["fit"], "quadratic");
  EXPECT_DOUBLE_EQ(j["probes"]["P2"]["fit_radius"].get<double>(), 7.5e-7);
  const json& d = j["probes"]["P2"]["D"];
  EXPECT_TRUE(d["sigma_xx"].is_null());
  EXPECT_NE(d["note"].get<std::string>().find("within 0.75 um"), std::string::npos) << d["note"];
}

TEST(Report, PointOutsideTheRunIsAnError) {
  const auto path = scratch("report_short.h5");
  write_grid_results(path, 3, 3, {0, 300});
  const tbc::ResultsFile r(path);
  tbc::post::ReportOptions o;
  EXPECT_NE(message_of([&] { tbc::post::report_json(r, o); }).find("cycle point B = 18300 s: outside the run's frames"), std::string::npos);
  o.points = {{"A", 300}};
  const json j = tbc::post::report_json(r, o);  // old-style probes (no count): count 1, scatter null, a note
  EXPECT_EQ(j["probes"]["P1"]["A"]["count"], 1);
  EXPECT_TRUE(j["probes"]["P1"]["A"]["scatter"]["sigma_xx"].is_null());
  EXPECT_FALSE(j["notes"].empty());
}


// Two cycles (points A1..D2): the per-cycle table holds each cycle's probe values at its A..D and
// the oxide at its end. On the 4 x 3 grid of 1 um discs (area fraction pi/4, the TGO the middle row,
// its top a straight 4 um line) the TGO's mean thickness is 4 discs / (pi/4) / 4 um = 1 um; one TC
// disc turning into TGO by D1 and a second by D2 add 0.25 um each (exact up to round-off, 1e-12).
// Exposure: 36000 s at T >= 1100 degC per cycle from the frames' temperatures.
TEST(Report, PerCycleProbesAndOxideOfTwoCycles) {
  const auto path = scratch("report_two_cycles.h5");
  const tbc::ResultsParticles p = grid_particles(4, 3);
  tbc::ResultsWriter w(path, p, 1.0, {{"solver", "implicit"}});
  tbc::ProbeSeries p1{"P1", 1, 1e-6, 0.5e-6, {}};
  p1.radius = 2.5e-7;
  p1.layer = 1;
  const std::vector<double> times = {0, 300, 18300, 36300, 36600, 36900, 54900, 72900, 73200};
  const std::vector<double> temps = {25, 1100, 1100, 1100, 25, 1100, 1100, 1100, 25};
  for (std::size_t k = 0; k < times.size(); ++k) {
    std::map<std::string, std::vector<double>> f;
    for (const char* name : {"ux", "uy", "theta", "sxx", "syy", "sxy", "von_mises"}) f[name].assign(p.size(), 0.0);
    std::vector<std::uint8_t> layer = p.layer;
    if (k >= 4) layer[8] = 2;  // by D1
    if (k >= 8) layer[9] = 2;  // by D2
    w.write_frame({times[k], 0.0, temps[k]}, f, layer);
    p1.series["time"].push_back(times[k]);
    p1.series["count"].push_back(3);
    for (const char* name : {"ux", "uy", "syy", "sxy", "von_mises"}) p1.series[name].push_back(0.0);
    p1.series["sxx"].push_back(-1e6 * double(k));  // -k MPa at frame k
  }
  w.write_probe(p1);
  w.commit();
  const tbc::ResultsFile r(path);
  tbc::post::ReportOptions o;
  o.points = tbc::post::reference_cycle_points(2);
  const json j = tbc::post::report_json(r, o);
  ASSERT_EQ(j["cycles"].size(), 2u);
  const json& c1 = j["cycles"][0];
  const json& c2 = j["cycles"][1];
  EXPECT_EQ(c1["cycle"], 1);
  EXPECT_EQ(c2["points"]["A"]["name"], "A2");
  EXPECT_DOUBLE_EQ(c2["points"]["A"]["time"].get<double>(), 36900);
  EXPECT_DOUBLE_EQ(c1["probes"]["P1"]["C"]["sigma_xx"].get<double>(), -3e6);
  EXPECT_DOUBLE_EQ(c2["probes"]["P1"]["A"]["sigma_xx"].get<double>(), -5e6);
  EXPECT_DOUBLE_EQ(c2["probes"]["P1"]["D"]["sigma_xx"].get<double>(), -8e6);
  EXPECT_EQ(c1["oxide"]["at"], "D1");
  EXPECT_NEAR(c1["oxide"]["interface_length"].get<double>(), 4e-6, 1e-18);
  EXPECT_NEAR(c1["oxide"]["mean_thickness"].get<double>(), 1.25e-6, 1e-18);
  EXPECT_NEAR(c1["oxide"]["grown"].get<double>(), 0.25e-6, 1e-18);
  EXPECT_NEAR(c2["oxide"]["grown"].get<double>(), 0.5e-6, 1e-18);
  EXPECT_NEAR(c1["oxide"]["exposure_time"].get<double>(), 36000, 1e-9);
  EXPECT_NEAR(c2["oxide"]["exposure_time"].get<double>(), 72000, 1e-9);
  EXPECT_NEAR(c2["oxide"]["theory_grown"].get<double>(), o.growth_constant * std::sqrt(72000.0), 1e-18);
  // The single-cycle comparison with the paper uses the first cycle's points.
  EXPECT_FALSE(j["comparison"].empty());
  const std::string md = tbc::post::report_markdown(j);
  EXPECT_NE(md.find("## Per cycle"), std::string::npos);
  EXPECT_NE(md.find("| 2 | D2 | 73200 | 1.5 | 0.5 | 20 |"), std::string::npos) << md;
}

TEST(Report, CyclePointNames) {
  using tbc::post::cycle_point_name;
  EXPECT_EQ(cycle_point_name("A"), std::make_pair(std::string("A"), 1));
  EXPECT_EQ(cycle_point_name("D12"), std::make_pair(std::string("D"), 12));
  EXPECT_EQ(cycle_point_name("E1").second, 0);
  EXPECT_EQ(cycle_point_name("A0").second, 0);
  EXPECT_EQ(cycle_point_name("B1x").second, 0);
  EXPECT_EQ(cycle_point_name("heat").second, 0);
}

// Cracks (bond_failure) on a 4 x 3 grid (rows BC 0..3, TGO 4..7, TC 8..11, radius 0.5 um) with
// two thermal cycles (points A1..D2, frames 1..8): bonds 0..8 join row neighbours, 9..12 cross
// BC/TGO (i, i + 4), 13..16 cross TGO/TC. Hand-set: from frame 3 (C1) bond 14 (5-9, TGO/TC) is
// broken and bond 10 (1-5, BC/TGO) half damaged; from frame 4 (D1) bond 7 (9-10, TC) is broken;
// from frame 6 (B2) bond 13 (4-8, TGO/TC) too. r_mu: BC 0.5, TGO 0.6, TC 0.8, so that the crack
// length a bond stands for, h = 2 r_mu r_mean, is 0.7 um across TGO/TC and 0.8 um in the TC.
tbc::Packing crack_packing() {
  const tbc::ResultsParticles p = grid_particles(4, 3);
  tbc::Packing pk;
  pk.x = p.x, pk.y = p.y, pk.radius = p.radius, pk.layer = p.layer;
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 3; ++i) pk.bond_i.push_back(4 * r + i), pk.bond_j.push_back(4 * r + i + 1);
  for (int i = 0; i < 8; ++i) pk.bond_i.push_back(i), pk.bond_j.push_back(i + 4);
  for (std::size_t b = 0; b < pk.bonds(); ++b) pk.bond_interface.push_back(pk.layer[pk.bond_i[b]] != pk.layer[pk.bond_j[b]]);
  return pk;
}

std::filesystem::path crack_results(const std::vector<tbc::post::NamedTime>& points) {
  const auto path = scratch("report_cracks.h5");
  const tbc::ResultsParticles p = grid_particles(4, 3);
  tbc::ResultsWriter w(path, p, 1.0, {{"solver", "implicit"}, {"r_mu", "BC=0.5,TGO=0.6,TC=0.8"}});
  w.declare_fields({{"bond_damage", "1", "bond damage D", tbc::FieldSpec::Site::kBond, {}, false, true}, {"bond_broken", "1", "1 where the bond is broken", tbc::FieldSpec::Site::kBond}});
  std::vector<double> times = {0};
  for (const auto& pt : points) times.push_back(pt.time);
  for (std::size_t k = 0; k < times.size(); ++k) {
    std::map<std::string, std::vector<double>> f;
    for (const char* name : {"ux", "uy", "theta", "sxx", "syy", "sxy", "von_mises"}) f[name].assign(p.size(), 0.0);
    std::vector<double> damage(17, 0.0);
    if (k >= 3) damage[14] = 1.0, damage[10] = 0.5;
    if (k >= 4) damage[7] = 1.0;
    if (k >= 6) damage[13] = 1.0;
    std::vector<double> broken(17);
    for (std::size_t b = 0; b < 17; ++b) broken[b] = damage[b] >= 1.0 ? 1.0 : 0.0;
    w.write_frame({times[k], 0.0, 25.0}, f, {}, {{"bond_damage", damage}, {"bond_broken", broken}});
  }
  w.commit();
  return path;
}

TEST(Report, CracksPerPointPerCycleAndTheFirstCrack) {
  tbc::post::ReportOptions o;
  o.points = tbc::post::reference_cycle_points(2);
  const tbc::ResultsFile r(crack_results(o.points));
  const tbc::Packing pk = crack_packing();
  o.packing = &pk;
  const json j = tbc::post::report_json(r, o);
  ASSERT_TRUE(j.contains("cracks")) << j.dump(1);
  const json& a1 = j["cracks"]["points"]["A1"]["regions"];  // frame 1: nothing yet
  EXPECT_EQ(a1["TC"]["broken"], 0);
  EXPECT_EQ(a1["TGO/TC"]["bonds"], 4);
  EXPECT_EQ(a1["BC/TGO"]["damaged"], 0);
  EXPECT_EQ(j["cracks"]["points"]["B1"]["regions"]["TGO/TC"]["broken"], 0);
  const json& b1 = j["cracks"]["points"]["C1"]["regions"];  // frame 3
  EXPECT_EQ(b1["TGO/TC"]["broken"], 1);
  EXPECT_EQ(b1["BC/TGO"]["broken"], 0);
  EXPECT_EQ(b1["BC/TGO"]["damaged"], 1);
  EXPECT_NEAR(b1["TGO/TC"]["crack_length"].get<double>(), 0.7e-6, 1e-15);
  // The TGO's top: two columns 2 um wide, flat at y = 2 um: 4 um long.
  EXPECT_NEAR(b1["TGO/TC"]["interface_length"].get<double>(), 4e-6, 1e-15);
  EXPECT_DOUBLE_EQ(b1["TGO/TC"]["delaminated_fraction"].get<double>(), 0.25);
  EXPECT_NEAR(b1["TGO/TC"]["delaminated_length_fraction"].get<double>(), 0.175, 1e-12);
  EXPECT_FALSE(b1["TC"].contains("delaminated_fraction"));
  const json& d1 = j["cracks"]["points"]["D1"]["regions"];  // frame 4 on: the TC bond too
  EXPECT_EQ(d1["TC"]["broken"], 1);
  EXPECT_NEAR(d1["TC"]["crack_length"].get<double>(), 0.8e-6, 1e-15);
  EXPECT_EQ(d1["TC"]["bonds"], 3);
  EXPECT_EQ(d1["BC"]["broken"], 0);
  EXPECT_EQ(j["cracks"]["points"]["D1"]["broken"], 2);
  // Per cycle, at its last point (D1: frame 4, D2: frame 8).
  ASSERT_EQ(j["cycles"].size(), 2u);
  EXPECT_EQ(j["cycles"][0]["cracks"]["regions"]["TGO/TC"]["broken"], 1);
  EXPECT_EQ(j["cycles"][1]["cracks"]["regions"]["TGO/TC"]["broken"], 2);
  EXPECT_NEAR(j["cycles"][1]["cracks"]["regions"]["TGO/TC"]["crack_length"].get<double>(), 1.4e-6, 1e-15);
  EXPECT_DOUBLE_EQ(j["cycles"][1]["cracks"]["regions"]["TGO/TC"]["delaminated_fraction"].get<double>(), 0.5);
  // The first crack: frame 3 (t = 36300 s, cycle 1), bond 14's midpoint (1.5, 2.0) um, TGO/TC;
  // a flat interface: no peak or valley.
  const json& f = j["cracks"]["first_crack"];
  EXPECT_EQ(f["frame"], 3);
  EXPECT_DOUBLE_EQ(f["time"].get<double>(), 36300);
  EXPECT_EQ(f["cycle"], 1);
  EXPECT_EQ(f["bond"], 14);
  EXPECT_NEAR(f["x"].get<double>(), 1.5e-6, 1e-15);
  EXPECT_NEAR(f["y"].get<double>(), 2.0e-6, 1e-15);
  EXPECT_EQ(f["region"], "TGO/TC");
  EXPECT_TRUE(f["interface_feature"].is_null());
  EXPECT_EQ(f["broken_in_frame"], 1);
  const std::string md = tbc::post::report_markdown(j);
  EXPECT_NE(md.find("First crack: frame 3, t = 36300 s, cycle 1, at (1.50, 2.00) um, TGO/TC"), std::string::npos) << md;
  EXPECT_NE(md.find("| D2 | TGO/TC | 2 | 0 | 4 | 1.4 | 50 % | 35 % |"), std::string::npos) << md;
  // Without the packing: a note and no crack section; a packing of another run: refused.
  o.packing = nullptr;
  const json n = tbc::post::report_json(r, o);
  EXPECT_FALSE(n.contains("cracks"));
  EXPECT_NE(n["notes"].dump().find("no packing was given"), std::string::npos);
  tbc::Packing other = pk;
  other.bond_i.pop_back(), other.bond_j.pop_back();
  o.packing = &other;
  EXPECT_THROW(tbc::post::report_json(r, o), tbc::InputError);
}

TEST(Report, NoCrackSectionWithoutBondDamage) {
  const tbc::ResultsFile r(tiny_cycle());
  const tbc::Packing pk = crack_packing();
  tbc::post::ReportOptions o;
  o.packing = &pk;
  const json j = tbc::post::report_json(r, o);
  EXPECT_FALSE(j.contains("cracks"));
}
// The place of the first crack on a rough interface: an 8 x 8 grid whose BC reaches y = 4 um in
// the left half and 2 um in the right (TGO two rows above it, TC above that): the BC/TGO interface
// has its peak on the left and its valley on the right. One TC bond broken above x = 1.5 um (a
// peak) or 6.5 um (a valley).
TEST(Report, FirstCrackAboveAPeakOrAValleyOfTheInterface) {
  for (const double x_crack : {1.5e-6, 6.5e-6}) {
    tbc::ResultsParticles p = grid_particles(8, 8);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int row = int(i / 8), bc_rows = p.x[i] < 4e-6 ? 4 : 2;
      p.layer[i] = std::uint8_t(row < bc_rows ? 1 : row < bc_rows + 2 ? 2 : 3);
    }
    tbc::Packing pk;
    pk.x = p.x, pk.y = p.y, pk.radius = p.radius, pk.layer = p.layer;
    for (int i = 0; i < 56; ++i) pk.bond_i.push_back(i), pk.bond_j.push_back(i + 8), pk.bond_interface.push_back(0);
    const int col = int(x_crack / 1e-6);
    const std::size_t cut = std::size_t(6 * 8 + col);  // rows 6-7 of that column, both TC
    const auto path = scratch("report_place.h5");
    {
      tbc::ResultsWriter w(path, p, 1.0, {{"solver", "implicit"}});
      w.declare_fields({{"bond_damage", "1", "bond damage D", tbc::FieldSpec::Site::kBond, {}, false, true}, {"bond_broken", "1", "1 where the bond is broken", tbc::FieldSpec::Site::kBond}});
      for (int k = 0; k < 2; ++k) {
        std::map<std::string, std::vector<double>> f;
        for (const char* name : {"ux", "uy", "theta", "sxx", "syy", "sxy", "von_mises"}) f[name].assign(p.size(), 0.0);
        std::vector<double> d(pk.bonds(), 0.0);
        if (k == 1) d[cut] = 1.0;
        w.write_frame({double(k), 0.0, 25.0}, f, {}, {{"bond_damage", d}, {"bond_broken", d}});
      }
      w.commit();
    }
    const tbc::ResultsFile r(path);
    tbc::post::ReportOptions o;
    o.points = {{"A", 1.0}};
    o.packing = &pk;
    const json f = tbc::post::report_json(r, o)["cracks"]["first_crack"];
    EXPECT_EQ(f["frame"], 1);
    EXPECT_EQ(f["region"], "TC");
    EXPECT_NEAR(f["x"].get<double>(), x_crack, 1e-15);
    const std::string feature = x_crack < 4e-6 ? "peak" : "valley";
    EXPECT_EQ(f["interface_feature"], feature);
    EXPECT_EQ(f["place"], "TC above a " + feature + " of the BC/TGO interface");
    EXPECT_EQ(f["cycle"], 1);  // at the time of A, the point of cycle 1
  }
}

}  // namespace
