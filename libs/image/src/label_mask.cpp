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
#include "tbc/core/resources.hpp"

namespace tbc {
namespace fs = std::filesystem;

std::uint8_t LabelMask::label_at(double x, double y) const {
  const int col = static_cast<int>(std::floor(x / pixel_size));
  const int row_from_bottom = static_cast<int>(std::floor(y / pixel_size));
  if (col < 0 || col >= labels.cols || row_from_bottom < 0 || row_from_bottom >= labels.rows) return kPore;
  return labels.at<std::uint8_t>(labels.rows - 1 - row_from_bottom, col);
}

namespace {
/// The metadata JSON (labels.json, --mask-meta); IoError if it cannot be opened, InputError if
/// it is not JSON, both naming the file.
nlohmann::json read_metadata_json(const fs::path& json_path) {
  std::ifstream f(json_path);
  if (!f) throw IoError(json_path.string() + ": cannot open metadata file");
  try {
    return nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    throw InputError(json_path.string() + ": not valid JSON (" + e.what() + ")");
  }
}

double pixel_size_from_json(const fs::path& json_path) {
  const nlohmann::json j = read_metadata_json(json_path);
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
  const nlohmann::json j = read_metadata_json(json_path);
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
  // The interface as a marching-squares contour through the pixel centres: it crosses the segment
  // between two 4-adjacent centres of different materials at its midpoint, and in each square of
  // four centres it joins the two crossings (a junction of three or four joins each crossing to the
  // square's middle). Drawn on a grid of a quarter pixel, where every such piece (along an axis or
  // at 45 degrees) falls on grid points; (4r, 4c) is the centre of pixel (r, c).
  constexpr int kFine = 4;
  const int gr = kFine * (l.rows - 1) + 1, gc = kFine * (l.cols - 1) + 1;
  {
    const double bytes = 5.0 * gr * gc + 4.0 * l.rows * l.cols * 4;
    require_memory(bytes, mask.source + ": the interface distance field (" + std::to_string(l.cols) + " x " +
                              std::to_string(l.rows) + " px)",
                   "crop or downsample the mask");
  }
  cv::Mat seeds(gr, gc, CV_8UC1, cv::Scalar(255));  // zero on the contour (distanceTransform's targets)
  auto differ = [](std::uint8_t a, std::uint8_t b) { return a != kPore && b != kPore && a != b; };
  auto draw = [&](int r0, int c0, int r1, int c1) {  // axis or 45-degree piece, grid coordinates
    const int n = std::max(std::abs(r1 - r0), std::abs(c1 - c0));
    for (int k = 0; k <= n; ++k) seeds.at<std::uint8_t>(r0 + (n ? (r1 - r0) * k / n : 0), c0 + (n ? (c1 - c0) * k / n : 0)) = 0;
  };
  for (int r = 0; r < l.rows; ++r)
    for (int c = 0; c < l.cols; ++c) {
      if (c + 1 < l.cols && differ(l.at<std::uint8_t>(r, c), l.at<std::uint8_t>(r, c + 1))) ++f.interfaces;
      if (r + 1 < l.rows && differ(l.at<std::uint8_t>(r, c), l.at<std::uint8_t>(r + 1, c))) ++f.interfaces;
    }
  if (f.interfaces == 0) return f;
  for (int r = 0; r + 1 < l.rows; ++r)
    for (int c = 0; c + 1 < l.cols; ++c) {
      const std::uint8_t a = l.at<std::uint8_t>(r, c), b = l.at<std::uint8_t>(r, c + 1), d = l.at<std::uint8_t>(r + 1, c),
                         e = l.at<std::uint8_t>(r + 1, c + 1);
      // Crossings on the square's sides (top, right, bottom, left) in grid coordinates.
      const int R = kFine * r, C = kFine * c, h = kFine / 2;
      const int pr[4] = {R, R + h, R + kFine, R + h}, pc[4] = {C + h, C + kFine, C + h, C};
      const bool cut[4] = {differ(a, b), differ(b, e), differ(d, e), differ(a, d)};
      int on[4], n = 0;
      for (int k = 0; k < 4; ++k)
        if (cut[k]) on[n++] = k;
      if (n == 1) draw(pr[on[0]], pc[on[0]], pr[on[0]], pc[on[0]]);  // the interface ends at a pore
      if (n == 2) draw(pr[on[0]], pc[on[0]], pr[on[1]], pc[on[1]]);
      if (n > 2)
        for (int k = 0; k < n; ++k) draw(pr[on[k]], pc[on[k]], R + h, C + h);
    }
  // A crossing at the image edge has one square only, which drew it; a lone crossing between two
  // rows of one column (1-pixel-wide masks) cannot occur: masks are at least 2 x 2.
  cv::Mat fine;
  cv::distanceTransform(seeds, fine, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  // Kept on the half-pixel grid (every other fine point): 16 bytes per mask pixel.
  f.distance.create(2 * l.rows - 1, 2 * l.cols - 1, CV_32FC1);
  const float to_metres = float(mask.pixel_size / kFine);
  for (int r = 0; r < f.distance.rows; ++r)
    for (int c = 0; c < f.distance.cols; ++c) f.distance.at<float>(r, c) = fine.at<float>(2 * r, 2 * c) * to_metres;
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
