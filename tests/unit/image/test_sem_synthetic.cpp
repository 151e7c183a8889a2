// Segmentation of synthetic SEM images against their ground truth (issue 5 tolerances):
// per-layer IoU >= 0.97 on clean images and >= 0.93 at realistic noise, mean TGO thickness within
// 2 px, TC porosity within 1 % (absolute). Images are 512 x 512 so the suite stays fast.
#include <gtest/gtest.h>

#include <cmath>

#include "tbc/core/errors.hpp"
#include "tbc/core/packing.hpp"
#include "tbc/image/sem_confidence.hpp"
#include "tbc/image/sem_report.hpp"
#include "tbc/image/sem_segment.hpp"
#include "tbc/image/synthetic_sem.hpp"

namespace {

struct Case {
  const char* name;
  bool rough;
  double noise, drift;
  double min_iou;  // issue 5: 0.97 clean, 0.93 at realistic noise
};

class SyntheticSegmentation : public ::testing::TestWithParam<Case> {};

TEST_P(SyntheticSegmentation, MatchesTruth) {
  const Case c = GetParam();
  tbc::SyntheticSemOptions o;
  o.rough = c.rough;
  o.noise_sigma = c.noise;
  o.drift = c.drift;
  o.seed = 7;
  const auto syn = tbc::make_synthetic_sem(o);
  const auto seg = tbc::segment_sem(syn.image);
  const double px = 1.0;  // measure in pixels
  const auto m = tbc::measure_segmentation(seg, px);
  for (int l = tbc::kBondCoat; l <= tbc::kTopCoat; ++l) {
    const double iou = tbc::label_iou(seg.labels, syn.truth, l);
    std::printf("[ %s ] label %d IoU %.4f\n", c.name, l, iou);
    EXPECT_GE(iou, c.min_iou) << c.name << " label " << l;
  }
  std::printf("[ %s ] pore IoU %.4f, TGO %.2f px (truth %.2f), porosity %.4f (truth %.4f), method %s\n", c.name,
              tbc::label_iou(seg.labels, syn.truth, tbc::kPore), m.tgo_thickness_mean, o.tgo_thickness, m.tc_porosity,
              syn.tc_porosity, seg.bc_tgo_method.c_str());
  EXPECT_NEAR(m.tgo_thickness_mean, o.tgo_thickness, 2.0);  // issue 5: within 2 px
  EXPECT_NEAR(m.tc_porosity, syn.tc_porosity, 0.01);        // issue 5: within 1 % (absolute)
  const auto conf = tbc::assess_segmentation(syn.image, seg);  // sem2mesh accepts it with the defaults
  EXPECT_TRUE(conf.pass()) << tbc::confidence_failure(conf, c.name);
}

INSTANTIATE_TEST_SUITE_P(Issue5, SyntheticSegmentation,
                         ::testing::Values(Case{"clean_sine", false, 0, 0, 0.97}, Case{"clean_rough", true, 0, 0, 0.97},
                                           Case{"noisy_sine", false, 15, 0.1, 0.93}, Case{"noisy_rough", true, 15, 0.1, 0.93}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SyntheticSem, DeterministicBySeed) {
  tbc::SyntheticSemOptions o;
  o.noise_sigma = 10;
  const auto a = tbc::make_synthetic_sem(o), b = tbc::make_synthetic_sem(o);
  EXPECT_EQ(cv::countNonZero(a.image != b.image), 0);
  o.seed = 2;
  const auto c = tbc::make_synthetic_sem(o);
  EXPECT_GT(cv::countNonZero(a.image != c.image), 0);
}

}  // namespace

namespace {

// Two layers and no oxide (top coat 200 over bond coat 150, Gaussian noise): "no TGO found".
// 2048 px: the edge contrast is measured on the image reduced to 1024 px there (0.3-1.5 then).
TEST(SyntheticSem, TwoLayersWithoutOxideAreRefused) {
  for (int n : {64, 256, 512, 2048})
    for (double sigma : {2.0, 8.0, 20.0}) {
      cv::Mat m(n, n, CV_32FC1, cv::Scalar(150));
      m(cv::Rect(0, 0, n, n * 45 / 100)).setTo(200);
      cv::Mat noise(n, n, CV_32FC1);
      cv::RNG rng(n + int(sigma));
      rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
      m += noise;
      cv::Mat g;
      m.convertTo(g, CV_8U);
      try {
        tbc::segment_sem(g, {}, "two_layers");
        ADD_FAILURE() << "no error for n = " << n << ", sigma = " << sigma;
      } catch (const tbc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("two_layers: no TGO found"), std::string::npos) << e.what();
      }
    }
}

}  // namespace

namespace {

// Several seeds at the benchmark's settings (noise 12, drift 0.1; bench/bench_image.cpp at 512 px):
// pores of the top coat close above the oxide must not pull the TGO/TC interface up or down
// (seed 1 did, oxide IoU 0.64, while the TGO/TC fit searched the whole column with a bond coat
// nearer the top-coat grey than the oxide). Issue 5's realistic-noise bound, 0.93, for each layer.
TEST(SyntheticSem, SeedsAtBenchmarkSettings) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    tbc::SyntheticSemOptions o;
    o.noise_sigma = 12;
    o.drift = 0.1;
    o.seed = seed;
    const auto syn = tbc::make_synthetic_sem(o);
    const auto seg = tbc::segment_sem(syn.image);
    for (int l = tbc::kBondCoat; l <= tbc::kTopCoat; ++l)
      EXPECT_GE(tbc::label_iou(seg.labels, syn.truth, l), 0.93) << "seed " << seed << " label " << l;
    const auto conf = tbc::assess_segmentation(syn.image, seg);  // sem2mesh accepts it with the defaults
    EXPECT_TRUE(conf.pass()) << tbc::confidence_failure(conf, "seed " + std::to_string(seed));
  }
}

}  // namespace

namespace {

// A thin oxide in a large image (issue 5: any size a microscope writes): 2048 x 2048 px with a
// 20 px oxide at realistic noise. The oxide grey was sampled from a strip 4 % of the height deep
// (82 px), mostly bond coat, and the run failed with "no TGO found" (at 4096 px the default 32 px
// oxide did the same). Issue 5's bounds: IoU >= 0.93 per layer, thickness within 2 px.
TEST(SyntheticSem, ThinOxideInALargeImage) {
  tbc::SyntheticSemOptions o;
  o.width = o.height = 2048;
  o.tgo_thickness = 20;
  o.amplitude = 64;
  o.wavelength = 1024;
  o.noise_sigma = 15;
  o.seed = 3;
  const auto syn = tbc::make_synthetic_sem(o);
  const auto seg = tbc::segment_sem(syn.image);
  for (int l = tbc::kBondCoat; l <= tbc::kTopCoat; ++l)
    EXPECT_GE(tbc::label_iou(seg.labels, syn.truth, l), 0.93) << "label " << l;
  const auto m = tbc::measure_segmentation(seg, 1.0);
  EXPECT_NEAR(m.tgo_thickness_mean, o.tgo_thickness, 2.0);
  const auto conf = tbc::assess_segmentation(syn.image, seg);  // sem2mesh accepts it with the defaults
  EXPECT_TRUE(conf.pass()) << tbc::confidence_failure(conf, "2048 px, 20 px oxide");
}

}  // namespace
