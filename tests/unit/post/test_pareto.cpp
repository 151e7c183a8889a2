// post pareto (issue 8, accuracy study): CSV reading, the non-dominated front, decade ticks, the PNG.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <fstream>

#include "post_test_util.hpp"
#include "tbc/post/pareto.hpp"

namespace tbc::post {
namespace {

std::filesystem::path write_csv(const std::string& name, const std::string& text) {
  const auto p = test::scratch(name);
  std::ofstream(p) << text;
  return p;
}

const char* kRuns =
    "case,route,particles,tolerance,seconds,peak_rss_mb,error,name\n"
    "tbc_cell,implicit-rkc,1000,1e-2,2.5,80,0.12,a\n"
    "tbc_cell,implicit-rkc,4000,1e-2,7.4,95,0.031,b\n"
    "tbc_cell,implicit-rkc,4000,1e-4,20,95,0.004,c\n"
    "tbc_cell,implicit-rkc,45000,1e-4,210,420,0,ref\n"
    "tbc_cell,implicit-heun,1000,1e-2,4.7,80,0.2,d\n"
    "elastic_tension,explicit,4000,1e-8,38.8,70,0.0031,e\n";

TEST(Pareto, ReadsRowsAndLeavesOutTheReference) {
  const auto d = read_pareto_csv(write_csv("runs.csv", kRuns));
  ASSERT_EQ(d.points.size(), 5u);
  ASSERT_EQ(d.left_out.size(), 1u);
  EXPECT_NE(d.left_out[0].find("ref"), std::string::npos);
  EXPECT_EQ(d.points[3].route, "implicit-heun");  // the reference row (error 0) is left out
  EXPECT_EQ(d.points[4].case_name, "elastic_tension");
  EXPECT_DOUBLE_EQ(d.points[1].seconds, 7.4);
  EXPECT_DOUBLE_EQ(d.points[1].error, 0.031);
  EXPECT_EQ(d.points[1].label, "4k, 1e-2");
  EXPECT_EQ(d.points[0].label, "1k, 1e-2");
}

TEST(Pareto, BadInputNamesTheFileAndLine) {
  EXPECT_NE(test::message_of([] { read_pareto_csv(write_csv("nocol.csv", "route,seconds\nx,1\n")); }).find("no column 'error'"),
            std::string::npos);
  const auto bad = test::message_of([] { read_pareto_csv(write_csv("bad.csv", "route,seconds,error\nx,1,0.1\nx,fast,0.1\n")); });
  EXPECT_NE(bad.find("bad.csv:3"), std::string::npos) << bad;
  EXPECT_NE(bad.find("not a number"), std::string::npos) << bad;
  EXPECT_NE(test::message_of([] { read_pareto_csv(write_csv("short.csv", "route,seconds,error\nx,1\n")); }).find("2 fields"),
            std::string::npos);
  EXPECT_NE(test::message_of([] { read_pareto_csv(write_csv("zero.csv", "route,seconds,error\nx,1,0\n")); }).find("no row"),
            std::string::npos);
}

TEST(Pareto, FrontKeepsTheNonDominatedInTimeOrder) {
  std::vector<ParetoPoint> p = {{"", "r", "slow-good", 10, 0.01, ""}, {"", "r", "fast-bad", 1, 0.1, ""},
                                {"", "r", "dominated", 12, 0.05, ""}, {"", "r", "mid", 3, 0.03, ""}};
  const auto f = pareto_front(p);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(p[f[0]].name, "fast-bad");
  EXPECT_EQ(p[f[1]].name, "mid");
  EXPECT_EQ(p[f[2]].name, "slow-good");
}

TEST(Pareto, DecadeTicksCoverTheRange) {
  EXPECT_EQ(decade_ticks(2.5, 210), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(decade_ticks(0.004, 0.12), (std::vector<int>{-3, -2, -1, 0}));
  EXPECT_EQ(decade_ticks(1, 1), (std::vector<int>{0, 1}));
  EXPECT_EQ(decade_ticks(3, 5), (std::vector<int>{0, 1}));
}

TEST(Pareto, DrawsAPngWithMarkersInTheRouteColours) {
  const auto d = read_pareto_csv(write_csv("plot.csv", kRuns));
  const auto png = test::scratch("pareto.png");
  ParetoPlot pl;
  pl.title = "test";
  write_pareto_plot(png, d.points, pl);
  const cv::Mat img = cv::imread(png.string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1100);
  EXPECT_EQ(img.rows, 750);
  // The first case's colour (tab10 blue, BGR 180,119,31) and the second's (orange) are drawn.
  int blue = 0, orange = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto c = img.at<cv::Vec3b>(y, x);
      blue += std::abs(c[0] - 180) < 8 && std::abs(c[1] - 119) < 8 && std::abs(c[2] - 31) < 8;
      orange += std::abs(c[0] - 14) < 8 && std::abs(c[1] - 127) < 8 && std::abs(c[2] - 255) < 8;
    }
  EXPECT_GT(blue, 4 * 60);  // four tbc_cell markers (and the legend swatch)
  EXPECT_GT(orange, 60);
  EXPECT_NE(test::message_of([&] { write_pareto_plot(png, {}, pl); }).find("no points"), std::string::npos);
}

}  // namespace
}  // namespace tbc::post
