// Drawing functions shared by the field maps and the plots (OpenCV, headless): tick positions,
// colour maps, text placement, number formatting. Internal to tbc_post.
#pragma once
#include <opencv2/core.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace tbc::post::draw {

/// About `target` "nice" tick values (1, 2, 5 x 10^k steps) covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
/// Compact number for ticks and titles: "300", "1.5", "-2e+03" (format_number, 3 digits when
/// |v| >= 1e7 or < 1e-3, else 6).
std::string compact(double v);
/// Colour (BGR) of t in [0, 1]: viridis, or blue-white-red when `diverging`.
cv::Scalar colour(double t, bool diverging);
/// Line colours of the plots (tab10).
cv::Scalar series_colour(std::size_t i);

enum class Align { kLeft, kCentre, kRight };
/// Text with its baseline at `at.y`, aligned horizontally at `at.x`. `scale` as in cv::putText.
void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.6, Align align = Align::kLeft,
          cv::Scalar colour = {0, 0, 0}, int thickness = 1);
/// Text turned 90 degrees (reading upward) centred at `centre`.
void vertical_text(cv::Mat& img, const std::string& s, cv::Point centre, double scale = 0.6);
/// Writes a PNG atomically; IoError naming the file on failure.
void write_png(const std::filesystem::path& path, const cv::Mat& img);

}  // namespace tbc::post::draw
