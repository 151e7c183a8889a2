// Line plots: axes with nice ticks, dashed markers with their names, a legend box, tab10 colours.
#include "tbc/post/plots.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/post/fields.hpp"
#include "draw.hpp"

namespace tbc::post {

std::vector<NamedTime> reference_cycle_points() { return {{"A", 300}, {"B", 18300}, {"C", 36300}, {"D", 36600}}; }

std::vector<NamedTime> parse_named_times(const std::string& text, const std::string& flag) {
  std::vector<NamedTime> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    NamedTime t;
    std::size_t used = 0;
    bool ok = eq != std::string::npos && eq > 0;
    if (ok) {
      t.name = item.substr(0, eq);
      try {
        t.time = std::stod(item.substr(eq + 1), &used);
      } catch (const std::exception&) {
        ok = false;
      }
      ok = ok && used == item.size() - eq - 1 && std::isfinite(t.time);
    }
    if (!ok) throw InputError(flag + " '" + item + "': expected NAME=TIME with TIME in seconds, e.g. A=300,B=18300");
    out.push_back(t);
  }
  if (out.empty()) throw InputError(flag + ": expected NAME=TIME,... (seconds)");
  return out;
}

void write_line_plot(const std::filesystem::path& png, const LinePlot& pl) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : pl.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.y[i])) x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
  if (x0 > x1) throw InputError("plot '" + pl.title + "': nothing to plot");
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y0 -= 0.5 + std::abs(y0) * 0.1, y1 += 0.5 + std::abs(y1) * 0.1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  const bool hours = x1 > 7200;
  const double xs = hours ? 1.0 / 3600 : 1.0;
  const int left = 95, right = 30, top = 55, bottom = 70;
  const int W = pl.width, H = pl.height, pw = W - left - right, ph = H - top - bottom;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double x) { return left + int(std::lround((x - x0) / (x1 - x0) * pw)); };
  auto py = [&](double y) { return top + int(std::lround((y1 - y) / (y1 - y0) * ph)); };
  for (double t : draw::nice_ticks(x0 * xs, x1 * xs, 8)) {
    const int x = px(t / xs);
    cv::line(img, {x, top}, {x, top + ph}, {230, 230, 230}, 1);
    cv::line(img, {x, top + ph}, {x, top + ph + 6}, {0, 0, 0}, 1);
    draw::text(img, draw::fmt(t), {x, top + ph + 24}, 0.55, draw::Align::kCentre);
  }
  for (double t : draw::nice_ticks(y0, y1, 7)) {
    const int y = py(t);
    cv::line(img, {left, y}, {left + pw, y}, {230, 230, 230}, 1);
    cv::line(img, {left - 6, y}, {left, y}, {0, 0, 0}, 1);
    draw::text(img, draw::fmt(t), {left - 9, y + 6}, 0.55, draw::Align::kRight);
  }
  if (y0 < 0 && y1 > 0) cv::line(img, {left, py(0)}, {left + pw, py(0)}, {150, 150, 150}, 1);
  draw::text(img, hours ? "time [h]" : "time [s]", {left + pw / 2, H - 18}, 0.6, draw::Align::kCentre);
  draw::vertical_text(img, pl.y_label, {20, top + ph / 2}, 0.6);
  // Cycle points: dashed verticals with their names at the top.
  for (const auto& m : pl.markers) {
    if (m.time < x0 || m.time > x1) continue;
    const int x = px(m.time);
    for (int y = top; y < top + ph; y += 10) cv::line(img, {x, y}, {x, std::min(y + 5, top + ph)}, {60, 60, 60}, 1);
  }
  cv::Mat plot = img(cv::Rect(left, top, pw, ph));
  for (std::size_t k = 0; k < pl.series.size(); ++k) {
    const auto& s = pl.series[k];
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.y[i])) pts.push_back({px(s.x[i]) - left, py(s.y[i]) - top});
    cv::polylines(plot, pts, false, draw::series_colour(k), 2, cv::LINE_AA);
    if (pts.size() <= 40)
      for (const auto& q : pts) cv::circle(plot, q, 3, draw::series_colour(k), cv::FILLED, cv::LINE_AA);
  }
  int last_x = -1000, row = 0;
  for (const auto& m : pl.markers) {  // names on top of the lines, stacked where close (C, D)
    if (m.time < x0 || m.time > x1) continue;
    const int x = px(m.time);
    row = x - last_x < 30 ? row + 1 : 0;
    last_x = x;
    const cv::Point at{x + (row ? -20 : 4), top + 20 + 22 * row};
    cv::rectangle(img, cv::Rect(at.x - 2, at.y - 16, 18, 20), {255, 255, 255}, cv::FILLED);
    draw::text(img, m.name, at, 0.6, draw::Align::kLeft, {60, 60, 60}, 2);
  }
  cv::rectangle(img, cv::Rect(left, top, pw, ph), {0, 0, 0}, 1);
  // Legend in the top corner (left or right) holding fewer data points.
  if (pl.series.size() > 1 || !pl.series.front().label.empty()) {
    int lw = 0;
    for (const auto& s : pl.series) {
      int base = 0;
      lw = std::max(lw, cv::getTextSize(s.label, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &base).width);
    }
    std::size_t in_left = 0, in_right = 0;
    for (const auto& sr : pl.series)
      for (std::size_t i = 0; i < sr.x.size(); ++i)
        if (std::isfinite(sr.y[i]) && py(sr.y[i]) < top + 40 + 24 * int(pl.series.size()))
          (px(sr.x[i]) < left + lw + 120 ? in_left : in_right) += px(sr.x[i]) < left + lw + 120 || px(sr.x[i]) > left + pw - lw - 120;
    const int lx = in_right <= in_left ? left + pw - lw - 60 : left + 60, ly = top + 48;
    cv::rectangle(img, cv::Rect(lx - 8, ly - 18, lw + 60, 24 * int(pl.series.size()) + 8), {255, 255, 255}, cv::FILLED);
    cv::rectangle(img, cv::Rect(lx - 8, ly - 18, lw + 60, 24 * int(pl.series.size()) + 8), {160, 160, 160}, 1);
    for (std::size_t k = 0; k < pl.series.size(); ++k) {
      const int y = ly + 24 * int(k);
      cv::line(img, {lx, y - 5}, {lx + 30, y - 5}, draw::series_colour(k), 2, cv::LINE_AA);
      draw::text(img, pl.series[k].label, {lx + 40, y}, 0.55);
    }
  }
  draw::text(img, pl.title, {left, 36}, 0.7, draw::Align::kLeft, {0, 0, 0}, 2);
  draw::write_png(png, img);
}

LinePlot probe_plot(const ResultsFile& res, const std::vector<std::string>& probes, const std::string& fld,
                    const std::vector<NamedTime>& markers) {
  LinePlot pl;
  const bool stress = is_stress(fld), length = fld == "ux" || fld == "uy";
  const double scale = stress ? 1e-6 : length ? 1e6 : 1.0;
  pl.y_label = fld + (stress ? " [MPa]" : length ? " [um]" : "");
  pl.title = fld + " at the probes";
  pl.markers = markers;
  const auto names = probes.empty() ? res.probe_names() : probes;
  if (names.empty()) throw InputError(res.path().string() + ": the run has no probes");
  for (const auto& n : names) {
    const ProbeSeries p = res.read_probe(n);
    auto it = p.series.find(fld);
    if (it == p.series.end()) {
      std::string have;
      for (const auto& [k, v] : p.series) have += (have.empty() ? "" : ", ") + k;
      throw IoError(res.path().string() + ": probe '" + n + "' has no series '" + fld + "' (series: " + have + ")");
    }
    Series s{n, {}, {}};
    // Averaged probes: frames where no particle of the probe's layer was within its radius
    // (count 0) carry no value and are left out of the line.
    const std::vector<double>* count = p.series.count("count") ? &p.series.at("count") : nullptr;
    for (std::size_t k = 0; k < it->second.size(); ++k)
      if (!count || (*count)[k] > 0) s.x.push_back(p.series.at("time")[k]), s.y.push_back(it->second[k] * scale);
    pl.series.push_back(std::move(s));
  }
  return pl;
}

LinePlot temperature_plot(const ResultsFile& res, const std::vector<NamedTime>& markers) {
  if (!res.has_temperature())
    throw InputError(res.path().string() + ": no temperature series (the frames carry no temperature attribute; the run had no thermal effect)");
  LinePlot pl;
  pl.title = "temperature history";
  pl.y_label = "T [C]";
  pl.markers = markers;
  Series s{"", {}, {}};
  for (std::size_t k = 0; k < res.frames(); ++k) s.x.push_back(res.frame_info(k).time), s.y.push_back(*res.frame_info(k).temperature);
  pl.series.push_back(std::move(s));
  return pl;
}

}  // namespace tbc::post
