// Line plots: axes with nice ticks, dashed markers with their names, a legend box, tab10 colours.
#include "tbc/post/plots.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/post/fields.hpp"
#include "draw.hpp"

namespace tbc::post {

std::vector<NamedTime> reference_cycle_points() { return {{"A", 300}, {"B", 18300}, {"C", 36300}, {"D", 36600}}; }

std::vector<NamedTime> reference_cycle_points(int cycles) {
  if (cycles < 1) throw InputError("reference cycle points: cycles = " + std::to_string(cycles) + ": expected >= 1");
  std::vector<NamedTime> out;
  for (int k = 0; k < cycles; ++k)
    for (const auto& p : reference_cycle_points())
      out.push_back({cycles == 1 ? p.name : p.name + std::to_string(k + 1), p.time + 36600.0 * k});
  return out;
}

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

std::vector<TimePanel> time_panels(double x0, double x1, const std::vector<NamedTime>& markers, int width) {
  // Pieces between consecutive marker times (and the ends); those under 3 % of the range get a
  // panel of their own, 18 % of the width; the pieces between them are merged into the others.
  std::vector<double> cuts = {x0};
  for (const auto& m : markers)
    if (m.time > x0 && m.time < x1) cuts.push_back(m.time);
  cuts.push_back(x1);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  const double span = x1 - x0;
  std::vector<std::pair<double, double>> pieces;  // [t0, t1] of each panel
  std::vector<bool> is_short;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const bool sh = cuts[i + 1] - cuts[i] < 0.03 * span;
    if (!pieces.empty() && !sh && !is_short.back()) pieces.back().second = cuts[i + 1];
    else pieces.push_back({cuts[i], cuts[i + 1]}), is_short.push_back(sh);
  }
  std::vector<TimePanel> panels;
  const std::size_t n_short = std::size_t(std::count(is_short.begin(), is_short.end(), true));
  if (n_short == 0 || n_short == pieces.size()) return {{x0, x1, 0, width}};
  double long_span = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (!is_short[i]) long_span += pieces[i].second - pieces[i].first;
  const double short_w = 0.18 * width, long_w = width - short_w * double(n_short);
  double at = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double w = is_short[i] ? short_w : long_w * (pieces[i].second - pieces[i].first) / long_span;
    panels.push_back({pieces[i].first, pieces[i].second, int(std::lround(at)), int(std::lround(at + w))});
    at += w;
  }
  panels.back().px1 = width;
  return panels;
}

void write_line_plot(const std::filesystem::path& png, const LinePlot& pl) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : pl.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.y[i])) x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
  // No point at all (every probe empty): the axes alone over the markers' span, the title saying
  // so; a plot is still written, so that a pipeline goes on to its report.
  const bool empty = x0 > x1;
  if (empty) {
    x0 = 0, x1 = 1, y0 = -1, y1 = 1;
    for (const auto& m : pl.markers) x1 = std::max(x1, m.time);
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y0 -= 0.5 + std::abs(y0) * 0.1, y1 += 0.5 + std::abs(y1) * 0.1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  // The legend goes right of the plot area (never over the data), the cycle-point names in a
  // strip above it (never under the legend or clipped at the edges).
  const bool legend = pl.series.size() > 1 || !pl.series.front().label.empty();
  int lw = 0;
  for (const auto& s : pl.series) {
    int base = 0;
    lw = std::max(lw, cv::getTextSize(s.label, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &base).width);
  }
  const int left = 95, right = legend ? lw + 70 : 30, top = pl.markers.empty() ? 55 : 80, bottom = 70;
  const int W = pl.width, H = pl.height, pw = W - left - right, ph = H - top - bottom;
  if (pw < 100 || ph < 100) throw InputError("plot '" + pl.title + "': " + std::to_string(W) + " x " + std::to_string(H) + " px is too small");
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const std::vector<TimePanel> panels = time_panels(x0, x1, pl.markers, pw);
  auto px = [&](double x) {  // piecewise linear over the panels (continuous, increasing)
    for (const auto& p : panels)
      if (x <= p.t1 || &p == &panels.back())
        return left + p.px0 + int(std::lround((x - p.t0) / (p.t1 - p.t0) * (p.px1 - p.px0)));
    return left + pw;
  };
  auto py = [&](double y) { return top + int(std::lround((y1 - y) / (y1 - y0) * ph)); };
  for (const auto& p : panels) {  // ticks per panel: seconds in a short one, hours past 2 h
    const bool hours = p.t1 - p.t0 > 7200;
    const double xs = hours ? 1.0 / 3600 : 1.0;
    int last = -1000;
    for (double t : draw::nice_ticks(p.t0 * xs, p.t1 * xs, std::max(2, (p.px1 - p.px0) / 90))) {
      const int x = left + p.px0 + int(std::lround((t / xs - p.t0) / (p.t1 - p.t0) * (p.px1 - p.px0)));
      cv::line(img, {x, top}, {x, top + ph}, {230, 230, 230}, 1);
      cv::line(img, {x, top + ph}, {x, top + ph + 6}, {0, 0, 0}, 1);
      const std::string label = draw::compact(t);
      int base = 0;
      const int w = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &base).width;
      if (x - w / 2 < last + 20) continue;  // too close to the previous label (at a panel boundary)
      draw::text(img, label, {x, top + ph + 24}, 0.55, draw::Align::kCentre);
      last = x + w / 2;
    }
    const std::string unit = hours ? "time [h]" : "time [s]";
    draw::text(img, unit, {left + (p.px0 + p.px1) / 2, H - 18}, 0.6, draw::Align::kCentre);
  }
  for (std::size_t i = 1; i < panels.size(); ++i) {  // panel boundaries: solid, with a break mark on the axis
    const int x = left + panels[i].px0;
    cv::line(img, {x, top}, {x, top + ph}, {120, 120, 120}, 1);
    for (int dx : {-3, 3}) cv::line(img, {x + dx - 3, top + ph + 6}, {x + dx + 3, top + ph - 6}, {0, 0, 0}, 1, cv::LINE_AA);
  }
  for (double t : draw::nice_ticks(y0, y1, 7)) {
    const int y = py(t);
    cv::line(img, {left, y}, {left + pw, y}, {230, 230, 230}, 1);
    cv::line(img, {left - 6, y}, {left, y}, {0, 0, 0}, 1);
    draw::text(img, draw::compact(t), {left - 9, y + 6}, 0.55, draw::Align::kRight);
  }
  if (y0 < 0 && y1 > 0) cv::line(img, {left, py(0)}, {left + pw, py(0)}, {150, 150, 150}, 1);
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
  // Cycle-point names centred over their lines, pushed apart where close (C and D are 300 s apart
  // on a 10 h axis) and kept inside the picture; a leader line joins a moved name to its line.
  struct Label {
    std::string name;
    int x, w, l;
  };
  std::vector<Label> labels;
  for (const auto& m : pl.markers) {
    if (m.time < x0 || m.time > x1) continue;
    int base = 0;
    const int w = cv::getTextSize(m.name, cv::FONT_HERSHEY_SIMPLEX, 0.6, 2, &base).width;
    labels.push_back({m.name, px(m.time), w, px(m.time) - w / 2});
  }
  std::sort(labels.begin(), labels.end(), [](const Label& a, const Label& b) { return a.x < b.x; });
  constexpr int kGap = 10;
  for (std::size_t i = 0; i < labels.size(); ++i)
    labels[i].l = std::max(i ? labels[i - 1].l + labels[i - 1].w + kGap : 4, labels[i].l);
  for (std::size_t i = labels.size(); i-- > 0;)
    labels[i].l = std::min(labels[i].l, (i + 1 < labels.size() ? labels[i + 1].l - kGap : W - 4) - labels[i].w);
  const int label_y = top - 14;
  for (const auto& lb : labels) {
    const int centre = lb.l + lb.w / 2;
    if (std::abs(centre - lb.x) > 2) cv::line(img, {centre, label_y + 3}, {lb.x, top}, {60, 60, 60}, 1, cv::LINE_AA);
    draw::text(img, lb.name, {lb.l, label_y}, 0.6, draw::Align::kLeft, {60, 60, 60}, 2);
  }
  cv::rectangle(img, cv::Rect(left, top, pw, ph), {0, 0, 0}, 1);
  if (legend) {
    const int lx = left + pw + 22, ly = top + 22;
    cv::rectangle(img, cv::Rect(lx - 8, ly - 18, lw + 56, 24 * int(pl.series.size()) + 8), {160, 160, 160}, 1);
    for (std::size_t k = 0; k < pl.series.size(); ++k) {
      const int y = ly + 24 * int(k);
      cv::line(img, {lx, y - 5}, {lx + 30, y - 5}, draw::series_colour(k), 2, cv::LINE_AA);
      draw::text(img, pl.series[k].label, {lx + 40, y}, 0.55);
    }
  }
  draw::text(img, empty ? pl.title + ": no value to plot" : pl.title, {left, 36}, 0.7, draw::Align::kLeft, {0, 0, 0}, 2);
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
    // Frames where no particle of the probe's layer was in its fit (fit_count 0; files without a
    // fit: its disc, count 0) carry no value and are left out of the line. The disc-mean series
    // (mean_<c>) go with the disc's count.
    const bool disc = fld.rfind("mean_", 0) == 0 || fld == "ux" || fld == "uy" || fld.rfind("scatter_", 0) == 0;
    const char* support = !disc && p.series.count("fit_count") ? "fit_count" : "count";
    const std::vector<double>* count = p.series.count(support) ? &p.series.at(support) : nullptr;
    for (std::size_t k = 0; k < it->second.size(); ++k)
      if (!count || (*count)[k] > 0) s.x.push_back(p.series.at("time")[k]), s.y.push_back(it->second[k] * scale);
    // An empty probe (no particle in its support at any frame) stays in the legend, marked, and
    // the others are drawn; a warning says so.
    if (std::none_of(s.y.begin(), s.y.end(), [](double y) { return std::isfinite(y); })) {
      s.label += " (no value)";
      s.x.clear(), s.y.clear();
      tbc::log_warning("plot '" + pl.title + "': probe '" + n + "' has no value of " + fld + " at any frame (no particle of its layer within its " +
                       (std::string(support) == "fit_count" ? "fit radius" : "radius") + "): left out of the plot");
    }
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
