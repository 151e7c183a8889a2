// Oxide scoring against a mask, the named tuning constants, the leave-one-out choice and the
// dark-line rule of the BC/TGO edge (libs/image/src/sem_accuracy.cpp, sem_segment.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "tbc/core/errors.hpp"
#include "tbc/image/sem_accuracy.hpp"
#include "tbc/image/synthetic_sem.hpp"

namespace {

tbc::Segmentation two_paths(int w, int h, int top, int bottom) {
  tbc::Segmentation s;
  s.labels = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  s.tgo_top.assign(w, top);
  s.bc_top.assign(w, bottom);
  return s;
}

TEST(OxideScore, BandAgainstMask) {
  const auto seg = two_paths(10, 40, 10, 20);  // band rows 10..19
  cv::Mat truth(40, 10, CV_8UC1, cv::Scalar(0));
  truth.rowRange(12, 22).setTo(1);  // rows 12..21, cracks (2) count as oxide too
  truth.row(21).setTo(2);
  const auto s = tbc::score_oxide(seg, truth);
  EXPECT_DOUBLE_EQ(s.iou, 8.0 / 12.0);
  EXPECT_DOUBLE_EQ(s.thickness, 10);
  EXPECT_DOUBLE_EQ(s.truth_thickness, 10);
  EXPECT_DOUBLE_EQ(s.thickness_error, 0);
  EXPECT_THROW(tbc::score_oxide(seg, cv::Mat(39, 10, CV_8UC1, cv::Scalar(0))), tbc::InputError);
}

TEST(SegmentParams, ByName) {
  tbc::SegmentOptions o;
  tbc::set_segment_param_text(o, "void_split=0.3");
  EXPECT_DOUBLE_EQ(o.void_split, 0.3);
  EXPECT_DOUBLE_EQ(tbc::get_segment_param(o, "void_split"), 0.3);
  try {
    tbc::set_segment_param(o, "nope", 1);
    FAIL();
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope': unknown; expected one of void_split"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tbc::set_segment_param_text(o, "void_split"), tbc::InputError);
  EXPECT_THROW(tbc::set_segment_param_text(o, "void_split=1x"), tbc::InputError);
  EXPECT_THROW(tbc::set_segment_param(o, "void_weight", -1), tbc::InputError);
}

TEST(LeaveOneOut, ChoosesOnTheOthers) {
  auto sc = [](double iou, double err) { return tbc::OxideScore{iou, 0, 0, err}; };
  // Candidate 1 is best on images 0 and 1 but misses the thickness on image 2; candidate 2 is
  // good everywhere but on image 0.
  const std::vector<std::vector<tbc::OxideScore>> scores = {
      {sc(0.90, 0.01), sc(0.90, 0.01), sc(0.90, 0.01)},
      {sc(0.99, 0.01), sc(0.99, 0.01), sc(0.95, 0.09)},
      {sc(0.80, 0.01), sc(0.95, 0.01), sc(0.95, 0.01)},
  };
  const auto f = tbc::leave_one_out(scores, 0.05);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].candidate, 2);  // on images 1, 2: candidate 2 (worst 0.95), candidate 1 breaks the limit
  EXPECT_EQ(f[1].candidate, 0);  // on 0, 2: candidate 0 (0.90) beats 2 (0.80); 1 breaks the limit
  EXPECT_EQ(f[2].candidate, 1);  // on 0, 1: candidate 1 (0.99)
  for (const auto& r : f) EXPECT_TRUE(r.constraint_met);
  // No candidate meets the limit: the smallest worst thickness error.
  const auto g = tbc::leave_one_out({{sc(0.9, 0.2), sc(0.9, 0.2)}, {sc(0.5, 0.1), sc(0.5, 0.1)}}, 0.05);
  EXPECT_EQ(g[0].candidate, 1);
  EXPECT_FALSE(g[0].constraint_met);
}

// Oxide and bond coat of one grey level with a dark line between them (as in NASA EBC 111418):
// the BC/TGO path runs along the line's middle, where the hand-made masks draw the boundary, not on
// one of its flanks.
TEST(DarkLine, BoundaryInItsMiddle) {
  tbc::SyntheticSemOptions o;
  o.width = o.height = 1024;  // the NASA images' size: valley_depth 0.007 is 7 px
  o.tgo_level = o.bc_level = 120;
  o.tgo_thickness = 120;
  o.amplitude = 16;
  o.wavelength = 512;
  o.pore_radius = 10;
  o.porosity = 0.02;
  const auto syn = tbc::make_synthetic_sem(o);
  cv::Mat img = syn.image.clone();
  // A line 6 px wide centred on the true interface; in the edge map, clipped 10 grey levels
  // either side of the layers' level, its flanks lie 11 px apart (blur), within 2 x 7 px.
  const int half = 3;
  for (int x = 0; x < img.cols; ++x) {
    const int c = static_cast<int>(std::lround(syn.bc_tgo_row[x]));
    for (int r = c - half; r < c + half; ++r) img.at<std::uint8_t>(r, x) = 60;
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
  cv::Mat noise(img.size(), CV_16SC1);
  cv::randn(noise, 0, 6);
  cv::Mat i16;
  img.convertTo(i16, CV_16SC1);
  i16 += noise;
  i16.convertTo(img, CV_8UC1);
  auto mean_offset = [&](double valley) {
    tbc::SegmentOptions opt;
    opt.valley_depth = valley;
    const auto seg = tbc::segment_sem(img, opt);
    double d = 0;
    for (int x = 0; x < img.cols; ++x) d += seg.bc_top[x] - syn.bc_tgo_row[x];
    return d / img.cols;
  };
  const double with = mean_offset(tbc::SegmentOptions{}.valley_depth), without = mean_offset(0);
  std::printf("[ dark line ] BC/TGO path %.1f px from the line's middle (%.1f px with |d/dy| alone)\n", with, without);
  EXPECT_LE(std::abs(with), 2.0);
  EXPECT_GE(std::abs(without), 3.0);  // the flank: why the rule exists
}

}  // namespace
