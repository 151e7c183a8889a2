// Confidence of a segmentation (tbc/image/sem_confidence.hpp): the bundled synthetic image passes
// every criterion by a stated margin; noise, a horizontal ramp, a checkerboard and a cross-section
// the wrong way up each fail the criterion that describes them.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tbc/image/sem_confidence.hpp"
#include "tbc/image/sem_segment.hpp"

namespace {

const tbc::ConfidenceCriterion& criterion(const tbc::SemConfidence& c, const std::string& name) {
  for (const auto& k : c.criteria)
    if (k.name == name) return k;
  throw std::runtime_error("no criterion " + name);
}

tbc::SemConfidence assess(const cv::Mat& grey) { return tbc::assess_segmentation(grey, tbc::segment_sem(grey)); }

const std::filesystem::path kBundled = std::filesystem::path(TBC_SOURCE_DIR) / "data" / "sem" / "synthetic_tbc.png";

// Measured 2026-12-21: separation 3.6 (threshold 1), layer_order 48.3 grey (10), tgo_dark 105 grey
// (10), continuity 1.0 (0.6), outer_layers 0.38 (0.02): every value at least 1.5 times its threshold
// (the score, the smallest ratio, is 1.67, set by continuity).
TEST(SemConfidence, BundledSyntheticImageAboveThresholdsByHalf) {
  const auto img = tbc::read_sem_image(kBundled);
  const auto c = tbc::assess_segmentation(img.grey, tbc::segment_sem(img.grey));
  for (const auto& k : c.criteria) {
    std::printf("[ bundled ] %s = %g (threshold %g)\n", k.name.c_str(), k.value, k.threshold);
    EXPECT_GE(k.value, 1.5 * k.threshold) << k.name;
  }
  EXPECT_GE(c.score, 1.5);
  EXPECT_TRUE(c.pass());
  // labels.json "confidence": each criterion with its value, threshold and verdict.
  const auto j = tbc::confidence_json(c);
  EXPECT_TRUE(j.at("pass").get<bool>());
  for (const char* name : {"separation", "layer_order", "tgo_dark", "continuity", "outer_layers"}) {
    EXPECT_DOUBLE_EQ(j.at(name).at("value").get<double>(), criterion(c, name).value) << name;
    EXPECT_DOUBLE_EQ(j.at(name).at("threshold").get<double>(), criterion(c, name).threshold) << name;
    EXPECT_TRUE(j.at(name).at("pass").get<bool>()) << name;
  }
}

TEST(SemConfidence, UpsideDownBundledImageFailsLayerOrder) {
  const auto img = tbc::read_sem_image(kBundled, std::nullopt, tbc::Orientation::kBcTop);
  const auto c = assess(img.grey);
  EXPECT_FALSE(c.pass());
  EXPECT_LT(criterion(c, "layer_order").value, 0);
  EXPECT_NE(tbc::confidence_failure(c, "up.png").find("up.png: segmentation not trusted: layer_order"), std::string::npos);
}

// The command-line test images (scripts/make_sem_untrusted_inputs.py): 128 x 128 px.
tbc::SemConfidence assess_input(const char* name) {
  return assess(tbc::read_sem_image(std::filesystem::path(TBC_SOURCE_DIR) / "tests" / "cli" / "inputs" / name).grey);
}

TEST(SemConfidence, NoiseFailsSeparationAndContinuity) {
  const auto c = assess_input("sem_noise.png");  // uniform 0..255
  EXPECT_FALSE(c.pass());
  EXPECT_FALSE(criterion(c, "separation").pass());
  EXPECT_FALSE(criterion(c, "continuity").pass());
}

TEST(SemConfidence, HorizontalRampFailsContinuity) {
  const auto c = assess_input("sem_ramp.png");  // grey rising left to right
  EXPECT_FALSE(c.pass());
  EXPECT_FALSE(criterion(c, "continuity").pass());
  EXPECT_FALSE(criterion(c, "tgo_dark").pass());
}

TEST(SemConfidence, CheckerboardFailsSeparation) {
  const auto c = assess_input("sem_checker.png");  // 16 px squares
  EXPECT_FALSE(c.pass());
  EXPECT_FALSE(criterion(c, "separation").pass());
  EXPECT_FALSE(criterion(c, "tgo_dark").pass());
}

}  // namespace
