// Field maps and plots drawn headless: size, a disc pixel carries the colour of its value, the
// layer interfaces are found where the labels change, unknown fields and frames are clear errors
// naming them, and no file is left after an error.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "post_test_util.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/post/field_map.hpp"
#include "tbc/post/plots.hpp"
#include "tbc/post/report.hpp"

namespace {
using namespace tbc::post;
using tbc::post::test::message_of;
using tbc::post::test::scratch;

TEST(PostMap, DrawsDiscsAxesAndInterfaces) {
  const auto h5 = scratch("map.h5");
  tbc::post::test::write_grid_results(h5, 12, 36, {0.0, 300.0});
  const tbc::ResultsFile r(h5);
  MapOptions o;
  o.field = "sxx";
  o.range = std::array<double, 2>{-20.0, 20.0};
  const auto png = scratch("map.png");
  const MapInfo info = write_field_map(png, r, 1, o);
  EXPECT_EQ(info.discs, r.particles().size());
  EXPECT_EQ(info.unit, "MPa");
  const cv::Mat img = cv::imread(png.string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, info.width);
  EXPECT_EQ(img.rows, info.height);
  EXPECT_GT(img.rows, img.cols);  // a 12 x 36 um cell is drawn tall
  // Interfaces of a 36-row grid in label thirds: between rows 11/12 and 23/24, i.e. y = 12, 24 um.
  const auto lines = layer_interfaces(r.particles().x, r.particles().y, r.particles().layer, 12);
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& q : lines[0]) EXPECT_NEAR(q[1], 12e-6, 1e-12);
  for (const auto& q : lines[1]) EXPECT_NEAR(q[1], 24e-6, 1e-12);
  // Range given: vmin/vmax as asked.
  EXPECT_EQ(info.vmin, -20.0);
  EXPECT_EQ(info.vmax, 20.0);
}

TEST(PostMap, UnknownFieldAndFrameNamed) {
  const auto h5 = scratch("map_err.h5");
  tbc::post::test::write_grid_results(h5, 4, 4, {0.0});
  const tbc::ResultsFile r(h5);
  MapOptions o;
  o.field = "creep_eq";
  const auto png = scratch("err.png");
  const std::string m = message_of([&] { write_field_map(png, r, 0, o); });
  EXPECT_NE(m.find("frame 0 has no field 'creep_eq' (optional: equivalent (von Mises) creep strain; the run did not write it)"), std::string::npos) << m;
  EXPECT_NE(message_of([&] { r.select_frame("5"); }).find("no frame 5 (frames 0..0)"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(PostPlot, ProbeAndTemperatureHistories) {
  const auto h5 = scratch("plot.h5");
  tbc::post::test::write_grid_results(h5, 4, 4, {0.0, 150.0, 300.0, 18300.0, 36300.0, 36600.0});
  const tbc::ResultsFile r(h5);
  const LinePlot p = probe_plot(r, {"P1", "P2"}, "sxx", reference_cycle_points());
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.y_label, "sxx [MPa]");
  EXPECT_NEAR(p.series[1].y[2], r.read_probe("P2").series.at("sxx")[2] * 1e-6, 1e-9);  // MPa
  const auto png = scratch("hist.png");
  write_line_plot(png, p);
  const cv::Mat img = cv::imread(png.string());
  EXPECT_EQ(img.cols, 1000);
  EXPECT_EQ(img.rows, 600);
  const LinePlot t = temperature_plot(r, reference_cycle_points());
  EXPECT_EQ(t.series[0].y[2], 1100.0);
  write_line_plot(scratch("temp.png"), t);
  EXPECT_NE(message_of([&] { probe_plot(r, {"P1"}, "creep_eq", {}); }).find("probe 'P1' has no series 'creep_eq'"), std::string::npos);
}

// An empty probe (no particle in its fit at any frame: fit_count 0) stays in the legend marked
// "(no value)" with no points, and the other probes are drawn; with every probe empty the plot is
// still written (the axes alone), so that a pipeline goes on to its report.
TEST(PostPlot, EmptyProbeIsLeftOutNotFatal) {
  const auto path = scratch("plot_empty.h5");
  const tbc::ResultsParticles p = tbc::post::test::grid_particles(4, 3);
  tbc::ResultsWriter w(path, p, 1.0, {{"solver", "implicit"}});
  tbc::ProbeSeries full{"P1", 0, 1e-6, 0.5e-6, {}}, empty{"P2", 0, 3e-6, 2.5e-6, {}};
  for (auto* q : {&full, &empty}) q->radius = 2.5e-7, q->layer = 1, q->fit = "quadratic", q->fit_radius = 1e-6;
  for (int k = 0; k < 3; ++k) {
    std::map<std::string, std::vector<double>> f;
    for (const char* name : {"ux", "uy", "theta", "sxx", "syy", "sxy", "von_mises"}) f[name].assign(p.size(), 0.0);
    w.write_frame({300.0 * k, 0.0, std::nullopt}, f, p.layer);
    for (auto* q : {&full, &empty}) {
      const bool has = q == &full;
      q->series["time"].push_back(300.0 * k);
      q->series["count"].push_back(0);  // no disc centre in either probe's disc
      q->series["fit_count"].push_back(has ? 9 : 0);
      for (const char* name : {"ux", "uy", "syy", "sxy", "von_mises", "se_sxx", "se_syy", "se_sxy", "mean_sxx", "mean_syy", "mean_sxy"})
        q->series[name].push_back(0.0);
      q->series["sxx"].push_back(has ? -1e6 * k : 0.0);
    }
  }
  w.write_probe(full);
  w.write_probe(empty);
  w.commit();
  const tbc::ResultsFile r(path);
  const LinePlot pl = probe_plot(r, {"P1", "P2"}, "sxx", {});
  ASSERT_EQ(pl.series.size(), 2u);
  EXPECT_EQ(pl.series[0].label, "P1");
  ASSERT_EQ(pl.series[0].y.size(), 3u);  // recovered values with no disc centre inside are plotted
  EXPECT_DOUBLE_EQ(pl.series[0].y[2], -2.0);
  EXPECT_EQ(pl.series[1].label, "P2 (no value)");
  EXPECT_TRUE(pl.series[1].x.empty());
  const auto png = scratch("plot_empty.png");
  write_line_plot(png, pl);
  EXPECT_FALSE(cv::imread(png.string()).empty());
  const LinePlot none = probe_plot(r, {"P2"}, "sxx", reference_cycle_points());
  const auto png2 = scratch("plot_none.png");
  write_line_plot(png2, none);
  EXPECT_EQ(cv::imread(png2.string()).cols, 1000);
  // The report: P1's recovered value with "no disc" beside it (a note says so), P2 null, "no disc".
  ReportOptions o;
  o.points = {{"A", 300.0}, {"B", 600.0}};
  const auto j = report_json(r, o);
  EXPECT_DOUBLE_EQ(j["probes"]["P1"]["B"]["sigma_xx"].get<double>(), -2e6);
  EXPECT_TRUE(j["probes"]["P1"]["B"]["disc_mean"]["sigma_xx"].is_null());
  EXPECT_NE(j["probes"]["P1"]["B"]["note"].get<std::string>().find("P1 at B: no disc"), std::string::npos);
  EXPECT_TRUE(j["probes"]["P2"]["B"]["sigma_xx"].is_null());
  const std::string md = report_markdown(j);
  EXPECT_NE(md.find("(+-"), std::string::npos) << md;
  EXPECT_NE(md.find("fit n = 9, no disc)"), std::string::npos) << md;
  EXPECT_NE(md.find("null (no disc, n = 0)"), std::string::npos) << md;
}

// The reference cycle's time axis: heating (0..A) and cooling (C..D) get panels of their own,
// 18 % of the width each; the axis is continuous and increasing. Without short pieces: one panel.
TEST(PostPlot, TimePanelsForTheThermalCycle) {
  const auto panels = time_panels(0.0, 36600.0, reference_cycle_points(), 1000);
  ASSERT_EQ(panels.size(), 3u);
  EXPECT_EQ(panels[0].t0, 0.0);
  EXPECT_EQ(panels[0].t1, 300.0);
  EXPECT_EQ(panels[1].t0, 300.0);
  EXPECT_EQ(panels[1].t1, 36300.0);  // A..B..C merged: neither piece is short
  EXPECT_EQ(panels[2].t1, 36600.0);
  EXPECT_EQ(panels[0].px0, 0);
  EXPECT_EQ(panels[0].px1, 180);
  EXPECT_EQ(panels[1].px0, 180);
  EXPECT_EQ(panels[2].px0, 820);
  EXPECT_EQ(panels[2].px1, 1000);
  const auto one = time_panels(0.0, 600.0, reference_cycle_points(), 800);  // A only, not short
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].px1, 800);
  EXPECT_EQ(time_panels(0.0, 36600.0, {}, 500).size(), 1u);
}

// A tall cell gives a narrow map: the title goes on two lines rather than off the picture.
TEST(PostMap, TitleFitsTheNarrowMapOfATallCell) {
  const auto h5 = scratch("map_title.h5");
  tbc::post::test::write_grid_results(h5, 12, 36, {0.0, 36300.0});
  const tbc::ResultsFile r(h5);
  MapOptions o;
  o.title_suffix = "(C)";
  const auto png = scratch("map_title.png");
  const MapInfo info = write_field_map(png, r, 1, o);
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_LT(info.width, 700);
  int dark_right = -1;  // rightmost dark pixel of the title rows
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < img.cols; ++x)
      if (img.at<unsigned char>(y, x) < 100) dark_right = std::max(dark_right, x);
  EXPECT_GT(dark_right, 200);              // the title is there
  EXPECT_LT(dark_right, img.cols - 12);    // and ends inside the picture
}

// Cracks over a field map: a 10 x 3 grid (1 um spacing) with its row and column neighbours bonded;
// the vertical bond 14-24 (TGO/TC) broken: a segment across it at (4.5, 2.0) um, 1 um long (the
// mean diameter), drawn at 140 px/um, 2 px wide: about 280 more dark pixels in the plot area than
// the same map without cracks. Frames without bond_broken, and a packing of another run, refused.
TEST(PostMap, CracksDrawnAsSegmentsAcrossTheBrokenBonds) {
  const tbc::ResultsParticles p = tbc::post::test::grid_particles(10, 3);
  tbc::Packing pk;
  pk.x = p.x, pk.y = p.y, pk.radius = p.radius, pk.layer = p.layer;
  std::size_t cut = 0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 10; ++i) {
      if (i + 1 < 10) pk.bond_i.push_back(10 * j + i), pk.bond_j.push_back(10 * j + i + 1);
      if (j + 1 < 3) {
        if (10 * j + i == 14) cut = pk.bonds();
        pk.bond_i.push_back(10 * j + i), pk.bond_j.push_back(10 * (j + 1) + i);
      }
    }
  const auto h5 = scratch("map_cracks.h5");
  {
    tbc::ResultsWriter w(h5, p, 1.0, {{"solver", "implicit"}});
    w.declare_fields({{"bond_damage", "1", "bond damage D", tbc::FieldSpec::Site::kBond, {}, false, true}, {"bond_broken", "1", "1 where the bond is broken", tbc::FieldSpec::Site::kBond}});
    std::map<std::string, std::vector<double>> f;
    for (const char* name : {"ux", "uy", "theta", "sxx", "syy", "sxy", "von_mises"}) f[name].assign(p.size(), 0.0);
    w.write_frame({0.0, 0.0, 25.0}, f);
    std::vector<double> broken(pk.bonds(), 0.0);
    broken[cut] = 1.0;
    w.write_frame({1.0, 0.0, 25.0}, f, {}, {{"bond_broken", broken}, {"bond_damage", broken}});
    w.commit();
  }
  const tbc::ResultsFile r(h5);
  MapOptions o;
  o.range = std::array<double, 2>{-1.0, 1.0};
  o.interfaces = false;
  const auto plain = scratch("map_plain.png"), cracked = scratch("map_cracked.png");
  const MapInfo a = write_field_map(plain, r, 1, o);
  o.cracks = &pk;
  const MapInfo b = write_field_map(cracked, r, 1, o);
  EXPECT_EQ(a.cracks, 0u);
  EXPECT_EQ(b.cracks, 1u);
  const cv::Mat ia = cv::imread(plain.string()), ib = cv::imread(cracked.string());
  ASSERT_EQ(ia.size(), ib.size());
  auto dark = [](const cv::Mat& m) {
    std::size_t n = 0;
    for (int y = 70; y < 60 + 420; ++y)
      for (int x = 85; x < 80 + 1400 - 5; ++x) {
        const auto c = m.at<cv::Vec3b>(y, x);
        n += c[0] < 80 && c[1] < 80 && c[2] < 80;
      }
    return n;
  };
  const double extra = double(dark(ib)) - double(dark(ia));
  EXPECT_GT(extra, 200) << extra;
  EXPECT_LT(extra, 450) << extra;
  // The segment lies at y = 2.0 um, from x = 4.0 to 5.0 um: dark at its middle, light 0.3 um above.
  const int top = ib.rows - (420 + 70) > 60 ? ib.rows - 70 - 420 : 60;
  const int cx = 80 + int(4.5 * 140), cy = top + int((3.0 - 2.0) * 140);
  const auto mid = ib.at<cv::Vec3b>(cy, cx), above = ib.at<cv::Vec3b>(cy - 42, cx);
  EXPECT_LT(int(mid[0]) + mid[1] + mid[2], 300);
  EXPECT_GT(int(above[0]) + above[1] + above[2], 600);
  // Frame 0 has no bond_broken; a packing with one bond fewer is another run's.
  EXPECT_NE(message_of([&] { write_field_map(scratch("map_c0.png"), r, 0, o); }).find("no per-bond field 'bond_broken'"),
            std::string::npos);
  tbc::Packing other = pk;
  other.bond_i.pop_back(), other.bond_j.pop_back();
  o.cracks = &other;
  EXPECT_NE(message_of([&] { write_field_map(scratch("map_c1.png"), r, 1, o); }).find("not the packing of this run"),
            std::string::npos);
}

}  // namespace

// A field of NaN (all, or some of the discs shown) is refused naming the field and the frame; it
// drew a uniform map with the range "-nan .. nan".
TEST(PostMap, NonFiniteFieldIsRefused) {
  for (const bool all : {true, false}) {
    const auto h5 = scratch(all ? "map_all_nan.h5" : "map_one_nan.h5");
    {
      tbc::ResultsParticles p{{0, 2e-6, 4e-6, 6e-6}, {0, 0, 1e-6, 1e-6}, {1e-6, 1e-6, 1e-6, 2e-6}, {1, 1, 2, 2}};
      tbc::ResultsWriter w(h5, p, 1.0);
      const double nan = std::nan("");
      std::map<std::string, std::vector<double>> f = {{"ux", {0, 0, 0, 0}}, {"uy", {0, 0, 0, 0}}, {"theta", {0, 0, 0, 0}},
                                                      {"sxx", {all ? nan : 1.0, nan, all ? nan : 2.0, all ? nan : 3.0}},
                                                      {"syy", {0, 0, 0, 0}}, {"sxy", {0, 0, 0, 0}}, {"von_mises", {1, 1, 1, 1}}};
      w.write_frame({0.0, 1.0, {}}, f, {});
      w.commit();
    }
    const tbc::ResultsFile r(h5);
    MapOptions o;
    o.field = "sxx";
    const auto png = scratch("nan.png");
    const std::string m = message_of([&] { write_field_map(png, r, 0, o); });
    EXPECT_NE(m.find(std::string("frame 0, field 'sxx': ") + (all ? "4" : "1") + " of the 4 values shown are NaN or Inf; nothing drawn"),
              std::string::npos) << m;
    EXPECT_FALSE(std::filesystem::exists(png));
  }
}
