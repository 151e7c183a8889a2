// Drawing functions: ticks, colour maps (viridis polynomial fit; a blue-white-red ramp), text.
#include "draw.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/format.hpp"

namespace tbc::post::draw {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, target), mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

std::string compact(double v) {
  return format_number(v, v != 0 && (std::abs(v) >= 1e7 || std::abs(v) < 1e-3) ? 3 : 6);
}

cv::Scalar colour(double t, bool diverging) {
  t = std::clamp(std::isfinite(t) ? t : 0.5, 0.0, 1.0);
  double r, g, b;
  if (diverging) {  // blue (0.23, 0.30, 0.75) -> white -> red (0.71, 0.02, 0.15), as "coolwarm" ends
    const double s = std::abs(2 * t - 1);
    const double end[3] = {t < 0.5 ? 0.23 : 0.71, t < 0.5 ? 0.30 : 0.02, t < 0.5 ? 0.75 : 0.15};
    r = 1 + (end[0] - 1) * s, g = 1 + (end[1] - 1) * s, b = 1 + (end[2] - 1) * s;
  } else {  // viridis, polynomial fit (max error ~1/255)
    r = 0.2777 + t * (0.1050 + t * (-0.3308 + t * (-4.6342 + t * (6.2282 + t * (4.7763 + t * -5.4354)))));
    g = 0.0054 + t * (1.4046 + t * (0.2148 + t * (-5.7991 + t * (14.1799 + t * (-13.7451 + t * 4.6459)))));
    b = 0.3341 + t * (1.3846 + t * (0.0951 + t * (-19.3324 + t * (56.6906 + t * (-65.3530 + t * 26.3124)))));
  }
  auto c = [](double v) { return std::clamp(v, 0.0, 1.0) * 255.0; };
  return {c(b), c(g), c(r)};
}

cv::Scalar series_colour(std::size_t i) {
  // Tableau's 10 colours, then their light partners (tab20), so that up to 20 series differ
  // (the accuracy study's Pareto plot has 14 cases).
  static const int rgb[20][3] = {{31, 119, 180},  {255, 127, 14},  {44, 160, 44},   {214, 39, 40},   {148, 103, 189},
                                 {140, 86, 75},   {227, 119, 194}, {127, 127, 127}, {188, 189, 34},  {23, 190, 207},
                                 {174, 199, 232}, {255, 187, 120}, {152, 223, 138}, {255, 152, 150}, {197, 176, 213},
                                 {196, 156, 148}, {247, 182, 210}, {199, 199, 199}, {219, 219, 141}, {158, 218, 229}};
  const int* c = rgb[i % 20];
  return {double(c[2]), double(c[1]), double(c[0])};
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, Align align, cv::Scalar col, int thickness) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &base);
  if (align == Align::kCentre) at.x -= sz.width / 2;
  if (align == Align::kRight) at.x -= sz.width;
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, col, thickness, cv::LINE_AA);
}

void vertical_text(cv::Mat& img, const std::string& s, cv::Point centre, double scale) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  cv::Mat tile(sz.height + base + 4, sz.width + 4, img.type(), cv::Scalar(255, 255, 255));
  cv::putText(tile, s, {2, sz.height + 2}, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 1, cv::LINE_AA);
  cv::Mat rot;
  cv::rotate(tile, rot, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = centre.x - rot.cols / 2, y0 = centre.y - rot.rows / 2;
  const cv::Rect r = cv::Rect(x0, y0, rot.cols, rot.rows) & cv::Rect(0, 0, img.cols, img.rows);
  if (r.area() > 0) rot(cv::Rect(r.x - x0, r.y - y0, r.width, r.height)).copyTo(img(r));
}

void write_png(const std::filesystem::path& path, const cv::Mat& img) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", img, buf)) throw IoError(path.string() + ": PNG encoding failed");
  write_text_atomic(path, std::string(buf.begin(), buf.end()));
}

}  // namespace tbc::post::draw
