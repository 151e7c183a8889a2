// sem2mesh outputs and input handling: the metadata keys scripts rely on, the mask read back by
// pack's reader, interface CSV in metres, orientation, crop, 16-bit and colour input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "tbc/core/errors.hpp"
#include "tbc/image/label_mask.hpp"
#include "tbc/image/sem_report.hpp"
#include "tbc/image/sem_segment.hpp"
#include "tbc/image/synthetic_sem.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tbc_sem_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

tbc::SyntheticSemOptions small() {
  tbc::SyntheticSemOptions o;
  o.width = 256;
  o.height = 256;
  o.tgo_thickness = 20;
  o.amplitude = 8;
  o.wavelength = 128;
  o.noise_sigma = 8;
  return o;
}

TEST(SemOutputs, MetadataKeysAndPackReader) {
  const auto dir = scratch("meta");
  const auto syn = tbc::make_synthetic_sem(small());
  cv::imwrite((dir / "in.png").string(), syn.image);
  const auto img = tbc::read_sem_image(dir / "in.png");
  const auto seg = tbc::segment_sem(img.grey);
  const double px = 5e-8;
  const auto m = tbc::measure_segmentation(seg, px);
  const auto paths = tbc::sem_output_paths(dir / "labels.png");
  const auto meta = tbc::sem_metadata(img, seg, m, px, paths);
  tbc::write_sem_outputs(paths, img, seg, meta);
  for (const auto& p : {paths.mask, paths.json, paths.interfaces, paths.overlay}) EXPECT_TRUE(fs::exists(p)) << p;
  std::ifstream f(paths.json);
  const auto j = nlohmann::json::parse(f);
  for (const char* key : {"pixel_size", "width_px", "height_px", "layer_fraction", "tc_porosity", "tgo_thickness_mean",
                          "tgo_thickness_std", "roughness_ra", "wavelength", "mask", "levels"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"pore", "BC", "TGO", "TC"}) EXPECT_TRUE(j["layer_fraction"].contains(key)) << key;
  EXPECT_EQ(j["mask"], "labels.png");
  EXPECT_EQ(j["width_px"], 256);
  // Thickness in metres: truth 20 px, issue tolerance 2 px.
  EXPECT_NEAR(j["tgo_thickness_mean"].get<double>(), 20 * px, 2 * px);
  // Sinusoid of wavelength 128 px: the dominant wavelength is exactly one DFT mode (256 / 2).
  EXPECT_NEAR(j["wavelength"].get<double>(), 128 * px, 1e-12);
  // pack's reader takes the mask and pixel size from the metadata.
  const auto mask = tbc::read_label_mask_from_metadata(paths.json);
  EXPECT_DOUBLE_EQ(mask.pixel_size, px);
  EXPECT_EQ(cv::countNonZero(mask.labels != seg.labels), 0);
  // CSV: header, then one row per column; y of the BC/TGO interface in metres from the bottom.
  std::ifstream csv(paths.interfaces);
  std::string line;
  int rows = 0;
  while (std::getline(csv, line))
    if (!line.empty() && line[0] != '#' && line[0] != 'x') ++rows;
  EXPECT_EQ(rows, 256);
  fs::remove_all(dir);
}

TEST(SemInput, OrientationTurnsTheImage) {
  const auto dir = scratch("orient");
  const auto syn = tbc::make_synthetic_sem(small());
  cv::Mat flipped, left;
  cv::rotate(syn.image, flipped, cv::ROTATE_180);               // BC at the top
  cv::rotate(syn.image, left, cv::ROTATE_90_CLOCKWISE);         // BC on the left
  cv::imwrite((dir / "top.png").string(), flipped);
  cv::imwrite((dir / "left.png").string(), left);
  const auto base = tbc::segment_sem(syn.image);
  for (const auto& [file, o] : {std::pair{"top.png", tbc::Orientation::kBcTop}, std::pair{"left.png", tbc::Orientation::kBcLeft}}) {
    const auto img = tbc::read_sem_image(dir / file, std::nullopt, o);
    const auto seg = tbc::segment_sem(img.grey);
    // Turned back exactly (a pixel permutation), so the same labels: TGO IoU >= 0.999.
    EXPECT_GE(tbc::label_iou(seg.labels, base.labels, 2), 0.999) << file;
  }
  EXPECT_THROW(tbc::parse_orientation("sideways"), tbc::InputError);
  fs::remove_all(dir);
}

TEST(SemInput, CropSixteenBitAndColour) {
  const auto dir = scratch("depth");
  const auto syn = tbc::make_synthetic_sem(small());
  cv::Mat wide, colour;
  syn.image.convertTo(wide, CV_16U, 256.0);
  cv::cvtColor(syn.image, colour, cv::COLOR_GRAY2BGR);
  cv::imwrite((dir / "w.png").string(), wide);
  cv::imwrite((dir / "c.png").string(), colour);
  const auto w = tbc::read_sem_image(dir / "w.png");
  EXPECT_EQ(w.bit_depth, 16);
  EXPECT_EQ(w.grey.type(), CV_8UC1);
  const auto c = tbc::read_sem_image(dir / "c.png", cv::Rect(10, 0, 200, 256));
  EXPECT_EQ(c.channels, 3);
  EXPECT_EQ(c.grey.cols, 200);
  EXPECT_EQ(cv::countNonZero(c.grey != syn.image(cv::Rect(10, 0, 200, 256))), 0);
  EXPECT_THROW(tbc::read_sem_image(dir / "c.png", cv::Rect(0, 0, 300, 10)), tbc::InputError);
  // 16-bit stretched to 8 bits keeps the segmentation: TGO IoU against the truth >= 0.93 (noisy case).
  EXPECT_GE(tbc::label_iou(tbc::segment_sem(w.grey).labels, syn.truth, 2), 0.93);
  fs::remove_all(dir);
}

}  // namespace
