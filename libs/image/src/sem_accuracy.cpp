// Oxide accuracy against hand-made masks, named tuning constants, leave-one-out selection.
#include "tbc/image/sem_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "tbc/core/errors.hpp"

namespace tbc {

namespace {

cv::Mat band_mask(const Segmentation& seg) {
  cv::Mat band(seg.labels.size(), CV_8UC1, cv::Scalar(0));
  for (int x = 0; x < band.cols; ++x)
    for (int r = seg.tgo_top[x]; r < seg.bc_top[x]; ++r) band.at<std::uint8_t>(r, x) = 255;
  return band;
}

struct NamedParam {
  const char* name;
  double SegmentOptions::*field;
};
// Only the real-valued constants; the integer ones (classes, max_step, ...) change the method's shape.
constexpr NamedParam kParams[] = {
    {"void_split", &SegmentOptions::void_split},         {"void_weight", &SegmentOptions::void_weight},
    {"texture_weight", &SegmentOptions::texture_weight}, {"edge_weight", &SegmentOptions::edge_weight},
    {"step_penalty", &SegmentOptions::step_penalty},     {"edge_gap", &SegmentOptions::edge_gap},
    {"smooth_sigma", &SegmentOptions::smooth_sigma},     {"valley_depth", &SegmentOptions::valley_depth},
    {"speck_radius", &SegmentOptions::speck_radius},     {"speck_area", &SegmentOptions::speck_area},
};

const NamedParam& find_param(const std::string& name) {
  for (const auto& p : kParams)
    if (name == p.name) return p;
  std::string valid;
  for (const auto& n : segment_param_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("segmentation parameter '" + name + "': unknown; expected one of " + valid);
}

}  // namespace

OxideScore score_oxide(const Segmentation& seg, const cv::Mat& truth) {
  if (truth.size() != seg.labels.size() || truth.type() != CV_8UC1)
    throw InputError("oxide mask is " + std::to_string(truth.cols) + "x" + std::to_string(truth.rows) +
                     " (8-bit, one channel expected); the image is " + std::to_string(seg.labels.cols) + "x" +
                     std::to_string(seg.labels.rows));
  const cv::Mat band = band_mask(seg), t = truth > 0;
  OxideScore s;
  const double uni = cv::countNonZero(band | t);
  s.iou = uni > 0 ? cv::countNonZero(band & t) / uni : 1.0;
  s.thickness = cv::countNonZero(band) / double(band.cols);
  s.truth_thickness = cv::countNonZero(t) / double(band.cols);
  s.thickness_error = s.truth_thickness > 0 ? (s.thickness - s.truth_thickness) / s.truth_thickness : 0.0;
  return s;
}

cv::Mat oxide_comparison_overlay(const cv::Mat& grey, const Segmentation& seg, const cv::Mat& truth) {
  const cv::Mat band = band_mask(seg), t = truth > 0;
  cv::Mat out;
  cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  cv::Mat tint = out.clone();
  tint.setTo(cv::Scalar(0, 200, 0), band & t);
  tint.setTo(cv::Scalar(0, 0, 255), band & ~t);
  tint.setTo(cv::Scalar(255, 0, 0), ~band & t);
  cv::addWeighted(out, 0.6, tint, 0.4, 0, out);
  auto polyline = [&](const std::vector<int>& rows, const cv::Scalar& colour) {
    std::vector<cv::Point> pts;
    for (int x = 0; x < static_cast<int>(rows.size()); ++x) pts.emplace_back(x, rows[x]);
    cv::polylines(out, pts, false, colour, std::max(1, grey.cols / 512));
  };
  polyline(seg.tgo_top, cv::Scalar(0, 255, 255));
  polyline(seg.bc_top, cv::Scalar(255, 0, 255));
  return out;
}

std::vector<std::string> segment_param_names() {
  std::vector<std::string> n;
  for (const auto& p : kParams) n.emplace_back(p.name);
  return n;
}

void set_segment_param(SegmentOptions& opt, const std::string& name, double value) {
  const NamedParam& p = find_param(name);
  if (!std::isfinite(value) || value < 0)
    throw InputError("segmentation parameter '" + name + "' = " + std::to_string(value) + ": expected a finite value >= 0");
  opt.*(p.field) = value;
}

void set_segment_param_text(SegmentOptions& opt, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string name = assignment.substr(0, eq);
  const std::string value = eq == std::string::npos ? std::string() : assignment.substr(eq + 1);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (eq == std::string::npos || value.empty() || used != value.size())
    throw InputError("--param '" + assignment + "': expected NAME=VALUE with a number");
  find_param(name);
  set_segment_param(opt, name, v);
}

double get_segment_param(const SegmentOptions& opt, const std::string& name) { return opt.*(find_param(name).field); }

std::vector<LooChoice> leave_one_out(const std::vector<std::vector<OxideScore>>& scores, double max_thickness_error) {
  TBC_VERIFY(!scores.empty(), "leave_one_out: no candidates");
  const std::size_t n = scores.front().size();
  std::vector<LooChoice> out;
  for (std::size_t h = 0; h < n; ++h) {
    LooChoice best;
    best.held_out = static_cast<int>(h);
    bool have = false;
    for (std::size_t c = 0; c < scores.size(); ++c) {
      LooChoice cur;
      cur.held_out = static_cast<int>(h);
      cur.candidate = static_cast<int>(c);
      cur.train_worst_iou = 1e300;
      for (std::size_t i = 0; i < n; ++i) {
        if (i == h) continue;
        cur.train_worst_iou = std::min(cur.train_worst_iou, scores[c][i].iou);
        cur.train_worst_thickness_error = std::max(cur.train_worst_thickness_error, std::abs(scores[c][i].thickness_error));
      }
      cur.constraint_met = cur.train_worst_thickness_error <= max_thickness_error;
      const bool better = !have || (cur.constraint_met && !best.constraint_met) ||
                          (cur.constraint_met == best.constraint_met &&
                           (cur.constraint_met ? cur.train_worst_iou > best.train_worst_iou
                                               : cur.train_worst_thickness_error < best.train_worst_thickness_error));
      if (better) best = cur;
      have = true;
    }
    out.push_back(best);
  }
  return out;
}

}  // namespace tbc
