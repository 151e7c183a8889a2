// Segmentation of the real NASA EBC cross-sections in ../shared/data/sem/ against their hand-made
// oxide masks (*_annot.tif: 1 oxide, 2 crack in the oxide; both count as oxide here). Issue 5 asks
// for oxide IoU >= 0.85 and mean oxide thickness within 5 %: IssueTargets asserts them, and
// OxideAgainstAnnotation asserts what sem2mesh reaches today less a margin, so that a change that
// makes an image worse fails. Skipped if the data is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <ostream>

#include "tbc/image/sem_accuracy.hpp"
#include "tbc/image/sem_confidence.hpp"

namespace {

struct RealCase {
  const char* stem;
  double min_iou;        // reached less 0.02, never below the issue target 0.85
  double max_thick_err;  // reached plus 1 %-point, never above the issue target 5 %
  bool thickness_target; // the image meets the 5 % target (asserted on its own below)
};

// Printed by the test list as the parameter: the image's stem (the default prints the struct's
// bytes, a pointer among them, and the ctest names then change from build to build).
void PrintTo(const RealCase& c, std::ostream* os) { *os << c.stem; }

class RealSem : public ::testing::TestWithParam<RealCase> {};

std::filesystem::path sem_data() { return std::filesystem::path(TBC_SOURCE_DIR) / ".." / "shared" / "data" / "sem"; }

/// Segments the case's image and scores its oxide band against the mask (oxide and cracks).
std::optional<tbc::OxideScore> score_case(const RealCase& c) {
  const auto image = sem_data() / (std::string(c.stem) + ".tif"), annot = sem_data() / (std::string(c.stem) + "_annot.tif");
  if (!std::filesystem::exists(image) || !std::filesystem::exists(annot)) return std::nullopt;
  const auto img = tbc::read_sem_image(image);
  const auto seg = tbc::segment_sem(img.grey, {}, image.string());
  const auto s = tbc::score_oxide(seg, cv::imread(annot.string(), cv::IMREAD_UNCHANGED));
  const auto conf = tbc::assess_segmentation(img.grey, seg);  // sem2mesh accepts it with the defaults
  EXPECT_TRUE(conf.pass()) << tbc::confidence_failure(conf, image.string());
  std::printf("[ %s ] oxide IoU %.3f, thickness %.1f px vs %.1f px (%+.1f %%), BC/TGO by %s\n", c.stem, s.iou, s.thickness,
              s.truth_thickness, 100 * s.thickness_error, seg.bc_tgo_method.c_str());
  return s;
}

TEST_P(RealSem, OxideAgainstAnnotation) {
  const auto s = score_case(GetParam());
  if (!s) GTEST_SKIP() << "no " << GetParam().stem << " in " << sem_data();
  EXPECT_GE(s->iou, GetParam().min_iou);
  EXPECT_LE(std::abs(s->thickness_error), GetParam().max_thick_err);
}

// Issue 5's targets themselves (IoU >= 0.85; mean thickness within 5 % where the image meets it).
TEST_P(RealSem, IssueTargets) {
  const auto s = score_case(GetParam());
  if (!s) GTEST_SKIP() << "no " << GetParam().stem << " in " << sem_data();
  EXPECT_GE(s->iou, 0.85);
  if (GetParam().thickness_target) {
    EXPECT_LE(std::abs(s->thickness_error), 0.05);
  }
}

// Bounds: what sem2mesh reaches (printed above) less a margin of 0.02 IoU and 1 %-point of
// thickness, but never looser than the issue's targets (0.85, 5 %). Reached (2026-12-13, with the
// dark-line edge and the speck zone): IoU 0.954 / 0.968 / 0.965 / 0.903, thickness error -0.4 /
// +0.1 / -0.0 / +4.7 %. The constants were chosen on these four images; the leave-one-out figures
// (pipelines/sem/loocv.sh, docs/sem2mesh.md) are the held-out estimate.
INSTANTIATE_TEST_SUITE_P(
    NasaEbc, RealSem,
    ::testing::Values(RealCase{"nasa_ebc_010417-4_S2480009", 0.93, 0.015, true},
                      RealCase{"nasa_ebc_050317-3_S0440019", 0.94, 0.011, true},
                      RealCase{"nasa_ebc_070516-3_S2470007", 0.94, 0.010, true},
                      RealCase{"nasa_ebc_111418-4_1426_100Cyc0032", 0.88, 0.050, true}),  // 4.7 % + 1 capped at the target
    [](const auto& info) {
      std::string n = info.param.stem;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace

namespace {

// The same cross-section at four times the pixel count, 4096 x 4096 (cubic upscaling, as a finer
// scan would give; about 2 s):
// the denoising scale follows the image size, so the oxide is found as well as at 1024 px (at a
// fixed 1.5 px this image lost its oxide/bond-coat line: "no TGO found"). Issue 5 targets.
TEST(RealSemScaled, FourTimesThePixels) {
  const std::filesystem::path dir = std::filesystem::path(TBC_SOURCE_DIR) / ".." / "shared" / "data" / "sem";
  const auto image = dir / "nasa_ebc_050317-3_S0440019.tif", annot = dir / "nasa_ebc_050317-3_S0440019_annot.tif";
  if (!std::filesystem::exists(image) || !std::filesystem::exists(annot)) GTEST_SKIP() << "no " << image;
  cv::Mat img = tbc::read_sem_image(image).grey, truth = cv::imread(annot.string(), cv::IMREAD_UNCHANGED) > 0;
  cv::resize(img, img, img.size() * 4, 0, 0, cv::INTER_CUBIC);
  cv::resize(truth, truth, truth.size() * 4, 0, 0, cv::INTER_NEAREST);
  const auto seg = tbc::segment_sem(img, {}, image.string());
  const auto sc = tbc::score_oxide(seg, truth);
  std::printf("[ 4x ] oxide IoU %.3f, thickness %.1f px vs %.1f px\n", sc.iou, sc.thickness, sc.truth_thickness);
  const auto conf = tbc::assess_segmentation(img, seg);  // sem2mesh accepts it with the defaults
  EXPECT_TRUE(conf.pass()) << tbc::confidence_failure(conf, "4x " + image.string());
  EXPECT_GE(sc.iou, 0.85);
  EXPECT_LE(std::abs(sc.thickness_error), 0.05);
}

// 070516 at twice the pixels (2048 px): its BC/TGO edge contrast, measured at full size, was 3.5
// (< 4: "no TGO found") though the path was right; measured as at 1024 px it is 5.78 (5.74 at 1x,
// 5.63 at 4x). Issue 5 targets.
TEST(RealSemScaled, TwiceThePixels) {
  const std::filesystem::path dir = std::filesystem::path(TBC_SOURCE_DIR) / ".." / "shared" / "data" / "sem";
  const auto image = dir / "nasa_ebc_070516-3_S2470007.tif", annot = dir / "nasa_ebc_070516-3_S2470007_annot.tif";
  if (!std::filesystem::exists(image) || !std::filesystem::exists(annot)) GTEST_SKIP() << "no " << image;
  cv::Mat img = tbc::read_sem_image(image).grey, truth = cv::imread(annot.string(), cv::IMREAD_UNCHANGED);
  cv::resize(img, img, img.size() * 2, 0, 0, cv::INTER_CUBIC);
  cv::resize(truth, truth, truth.size() * 2, 0, 0, cv::INTER_NEAREST);
  const auto seg = tbc::segment_sem(img, {}, image.string());
  const auto sc = tbc::score_oxide(seg, truth);
  const auto conf = tbc::assess_segmentation(img, seg);  // sem2mesh accepts it with the defaults
  EXPECT_TRUE(conf.pass()) << tbc::confidence_failure(conf, "2x " + image.string());
  std::printf("[ 2x ] oxide IoU %.3f, thickness error %+.1f %%\n", sc.iou, 100 * sc.thickness_error);
  EXPECT_GE(sc.iou, 0.85);
  EXPECT_LE(std::abs(sc.thickness_error), 0.05);
}

}  // namespace
