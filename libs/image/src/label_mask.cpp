// Label-mask reading with the checks that keep bad masks out of `pack`.
#include "tbc/image/label_mask.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tbc/core/errors.hpp"
#include "tbc/image/image_file.hpp"
#include "tbc/core/packing.hpp"

namespace tbc {
namespace fs = std::filesystem;

std::uint8_t LabelMask::label_at(double x, double y) const {
  const int col = static_cast<int>(std::floor(x / pixel_size));
  const int row_from_bottom = static_cast<int>(std::floor(y / pixel_size));
  if (col < 0 || col >= labels.cols || row_from_bottom < 0 || row_from_bottom >= labels.rows) return kPore;
  return labels.at<std::uint8_t>(labels.rows - 1 - row_from_bottom, col);
}

namespace {
double pixel_size_from_json(const fs::path& json_path) {
  std::ifstream f(json_path);
  if (!f) throw IoError(json_path.string() + ": cannot open metadata file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    throw InputError(json_path.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.contains("pixel_size") || !j["pixel_size"].is_number())
    throw InputError(json_path.string() + ": field 'pixel_size' missing or not a number (expected metres)");
  return j["pixel_size"].get<double>();
}
}  // namespace

LabelMask read_label_mask(const fs::path& path, std::optional<double> pixel_size) {
  if (!fs::exists(path)) throw IoError(path.string() + ": mask file does not exist");
  // Masks are PNG by definition (docs/formats.md): check the signature before decoding, so that no
  // other of OpenCV's codecs ever sees a file named as a mask.
  {
    std::ifstream f(path, std::ios::binary);
    char sig[8] = {};
    f.read(sig, 8);
    static const char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
    if (f.gcount() != 8 || !std::equal(sig, sig + 8, kPng))
      throw IoError(path.string() + ": not a readable image (expected an 8-bit label PNG)");
  }
  cv::Mat img = decode_image(path, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw IoError(path.string() + ": not a readable image (expected an 8-bit label PNG)");
  if (img.depth() != CV_8U)
    throw InputError(path.string() + ": mask must be 8-bit (one byte per pixel), found another bit depth");
  if (img.channels() == 3 || img.channels() == 4) {
    std::vector<cv::Mat> ch;
    cv::split(img, ch);
    if (cv::countNonZero(ch[0] != ch[1]) != 0 || cv::countNonZero(ch[0] != ch[2]) != 0)
      throw InputError(path.string() + ": mask is a colour image; expected one channel of labels 0..3");
    img = ch[0];
  } else if (img.channels() != 1) {
    throw InputError(path.string() + ": mask must have one channel");
  }
  if (img.cols < 2 || img.rows < 2)
    throw InputError(path.string() + ": mask is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                     " pixels; expected at least 2x2");
  double max_label = 0;
  cv::Point where;
  cv::minMaxLoc(img, nullptr, &max_label, nullptr, &where);
  if (max_label > kMaxLabel)
    throw InputError(path.string() + ": unknown label " + std::to_string(static_cast<int>(max_label)) + " at pixel (" +
                     std::to_string(where.x) + ", " + std::to_string(where.y) +
                     "); expected 0 (pore), 1 (BC), 2 (TGO) or 3 (TC)");
  if (cv::countNonZero(img) == 0) throw InputError(path.string() + ": mask holds no material (every pixel is label 0, pore)");

  LabelMask m;
  m.labels = img;
  m.source = path.string();
  if (pixel_size) {
    m.pixel_size = *pixel_size;
  } else {
    fs::path meta = path;
    meta.replace_extension(".json");
    if (!fs::exists(meta))
      throw InputError(path.string() + ": no pixel size given (--pixel-size) and no metadata file " + meta.string());
    m.pixel_size = pixel_size_from_json(meta);
  }
  if (!(m.pixel_size > 0) || !std::isfinite(m.pixel_size))
    throw InputError(path.string() + ": pixel size " + std::to_string(m.pixel_size) + " m; expected a positive length in metres");
  return m;
}

fs::path label_mask_path_from_metadata(const fs::path& json_path) {
  std::ifstream f(json_path);
  if (!f) throw IoError(json_path.string() + ": cannot open metadata file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    throw InputError(json_path.string() + ": not valid JSON (" + e.what() + ")");
  }
  fs::path mask = json_path;
  mask.replace_extension(".png");
  if (j.contains("mask")) {
    if (!j["mask"].is_string()) throw InputError(json_path.string() + ": field 'mask' must be a file name");
    mask = json_path.parent_path() / j["mask"].get<std::string>();
  }
  return mask;
}

InterfaceDistanceField interface_distance_field(const LabelMask& mask) {
  const cv::Mat& l = mask.labels;
  InterfaceDistanceField f;
  f.pixel_size = mask.pixel_size;
  f.rows = l.rows;
  // Grid of half the pixel spacing: (2r, 2c) a pixel centre, (2r, 2c + 1) the midpoint of the edge
  // between pixels (r, c) and (r, c + 1), (2r + 1, 2c) that between (r, c) and (r + 1, c). Zero
  // marks an interface edge's midpoint (distanceTransform measures to the nearest zero).
  cv::Mat seeds(2 * l.rows - 1, 2 * l.cols - 1, CV_8UC1, cv::Scalar(255));
  auto differ = [](std::uint8_t a, std::uint8_t b) { return a != kPore && b != kPore && a != b; };
  for (int r = 0; r < l.rows; ++r) {
    const auto* row = l.ptr<std::uint8_t>(r);
    const auto* below = r + 1 < l.rows ? l.ptr<std::uint8_t>(r + 1) : nullptr;
    for (int c = 0; c < l.cols; ++c) {
      if (c + 1 < l.cols && differ(row[c], row[c + 1])) seeds.at<std::uint8_t>(2 * r, 2 * c + 1) = 0, ++f.interfaces;
      if (below && differ(row[c], below[c])) seeds.at<std::uint8_t>(2 * r + 1, 2 * c) = 0, ++f.interfaces;
    }
  }
  if (f.interfaces == 0) return f;
  cv::distanceTransform(seeds, f.distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  f.distance *= 0.5 * mask.pixel_size;  // grid steps of half a pixel -> metres
  return f;
}

double InterfaceDistanceField::at(double x, double y) const {
  // Grid coordinates: column u = 2 (x / p - 1/2), row from the top v = 2 (rows - 1/2 - y / p).
  const double u = std::clamp(2 * (x / pixel_size - 0.5), 0.0, double(distance.cols - 1));
  const double v = std::clamp(2 * (rows - 0.5 - y / pixel_size), 0.0, double(distance.rows - 1));
  const int c0 = std::min(int(u), distance.cols - 2), r0 = std::min(int(v), distance.rows - 2);
  const double a = u - c0, b = v - r0;
  const float* top = distance.ptr<float>(r0);
  const float* bottom = distance.ptr<float>(r0 + 1);
  return (1 - b) * ((1 - a) * top[c0] + a * top[c0 + 1]) + b * ((1 - a) * bottom[c0] + a * bottom[c0 + 1]);
}

LabelMask read_label_mask_from_metadata(const fs::path& json_path) {
  const fs::path mask = label_mask_path_from_metadata(json_path);
  return read_label_mask(mask, pixel_size_from_json(json_path));
}

}  // namespace tbc
