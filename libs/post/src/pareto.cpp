// Pareto plot of an accuracy study: CSV reading, the non-dominated front, log-log drawing.
#include "tbc/post/pareto.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "draw.hpp"

namespace tbc::post {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Parses a number; nullopt-like flag through `ok`. Empty is "no value" (ok, not finite).
double parse_number(const std::string& s, bool& ok) {
  ok = true;
  if (s.empty()) return std::nan("");
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    ok = false;
  }
  if (used != s.size()) ok = false;
  return v;
}

std::string percent(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g %%", v * 100);
  return b;
}

// Marker of route k: filled circle, square, triangle, diamond, down triangle, then outlined ones.
void marker(cv::Mat& img, cv::Point c, std::size_t k, cv::Scalar col, int r = 7) {
  const int shape = int(k % 5), thick = k >= 5 ? 2 : cv::FILLED;
  auto poly = [&](std::vector<cv::Point> p) {
    if (thick == cv::FILLED) cv::fillPoly(img, std::vector<std::vector<cv::Point>>{p}, col, cv::LINE_AA);
    else cv::polylines(img, p, true, col, 2, cv::LINE_AA);
    cv::polylines(img, p, true, {40, 40, 40}, 1, cv::LINE_AA);
  };
  switch (shape) {
    case 0:
      cv::circle(img, c, r, col, thick, cv::LINE_AA);
      cv::circle(img, c, r, {40, 40, 40}, 1, cv::LINE_AA);
      break;
    case 1: poly({{c.x - r, c.y - r}, {c.x + r, c.y - r}, {c.x + r, c.y + r}, {c.x - r, c.y + r}}); break;
    case 2: poly({{c.x, c.y - r - 1}, {c.x + r + 1, c.y + r}, {c.x - r - 1, c.y + r}}); break;
    case 3: poly({{c.x, c.y - r - 2}, {c.x + r + 2, c.y}, {c.x, c.y + r + 2}, {c.x - r - 2, c.y}}); break;
    default: poly({{c.x, c.y + r + 1}, {c.x + r + 1, c.y - r}, {c.x - r - 1, c.y - r}}); break;
  }
}

}  // namespace

ParetoData read_pareto_csv(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw IoError(csv.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv.string() + ": empty file (expected a header with route, seconds, error)");
  const auto header = split_csv(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* need : {"route", "seconds", "error"})
    if (!col.count(need)) throw InputError(csv.string() + ":1: no column '" + need + "' (the header needs route, seconds, error)");
  const bool has_case = col.count("case"), has_name = col.count("name"), has_n = col.count("particles"),
             has_tol = col.count("tolerance");
  ParetoData d;
  for (int ln = 2; std::getline(in, line); ++ln) {
    if (line.empty() || line == "\r") continue;
    const auto f = split_csv(line);
    const std::string at = csv.string() + ":" + std::to_string(ln);
    if (f.size() != header.size())
      throw InputError(at + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    ParetoPoint p;
    p.route = f[col["route"]];
    p.case_name = has_case ? f[col["case"]] : "";
    p.name = has_name && !f[col["name"]].empty() ? f[col["name"]] : "row " + std::to_string(ln);
    if (has_n && !f[col["particles"]].empty()) {
      const std::string n = f[col["particles"]];
      p.label = n.size() > 3 && n.substr(n.size() - 3) == "000" ? n.substr(0, n.size() - 3) + "k" : n;
    }
    if (has_tol && !f[col["tolerance"]].empty()) p.label += (p.label.empty() ? "" : ", ") + f[col["tolerance"]];
    bool ok_s = true, ok_e = true;
    p.seconds = parse_number(f[col["seconds"]], ok_s);
    p.error = parse_number(f[col["error"]], ok_e);
    if (!ok_s) throw InputError(at + ": seconds '" + f[col["seconds"]] + "': not a number");
    if (!ok_e) throw InputError(at + ": error '" + f[col["error"]] + "': not a number");
    if (p.route.empty()) throw InputError(at + ": empty route");
    if (!(std::isfinite(p.seconds) && p.seconds > 0 && std::isfinite(p.error) && p.error > 0)) {
      d.left_out.push_back(p.name + " (seconds " + f[col["seconds"]] + ", error " + f[col["error"]] + ")");
      continue;
    }
    d.points.push_back(p);
  }
  if (d.points.empty())
    throw InputError(csv.string() + ": no row with seconds > 0 and error > 0 to plot (" + std::to_string(d.left_out.size()) +
                     " left out)");
  return d;
}

std::vector<std::size_t> pareto_front(const std::vector<ParetoPoint>& pts) {
  std::vector<std::size_t> idx(pts.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return pts[a].seconds != pts[b].seconds ? pts[a].seconds < pts[b].seconds : pts[a].error < pts[b].error;
  });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (std::size_t i : idx)
    if (pts[i].error < best) front.push_back(i), best = pts[i].error;
  return front;
}

std::vector<int> decade_ticks(double lo, double hi) {
  if (!(lo > 0) || !(hi >= lo) || !std::isfinite(hi)) throw InputError("decade_ticks: expected 0 < lo <= hi");
  int a = int(std::floor(std::log10(lo) + 1e-9)), b = int(std::ceil(std::log10(hi) - 1e-9));
  if (b <= a) b = a + 1;
  std::vector<int> k;
  for (int i = a; i <= b; ++i) k.push_back(i);
  return k;
}

void write_pareto_plot(const std::filesystem::path& png, const std::vector<ParetoPoint>& pts, const ParetoPlot& pl) {
  if (pts.empty()) throw InputError("pareto plot '" + pl.title + "': no points");
  double s0 = INFINITY, s1 = 0, e0 = INFINITY, e1 = 0;
  for (const auto& p : pts) s0 = std::min(s0, p.seconds), s1 = std::max(s1, p.seconds), e0 = std::min(e0, p.error), e1 = std::max(e1, p.error);
  for (double c : pl.classes) e0 = std::min(e0, c), e1 = std::max(e1, c);
  const auto xt = decade_ticks(s0, s1), yt = decade_ticks(e0, e1);
  const double lx0 = xt.front(), lx1 = xt.back(), ly0 = yt.front(), ly1 = yt.back();
  // Routes (marker shapes) and cases (colours) in order of first appearance.
  std::vector<std::string> routes, cases;
  for (const auto& p : pts) {
    if (std::find(routes.begin(), routes.end(), p.route) == routes.end()) routes.push_back(p.route);
    if (std::find(cases.begin(), cases.end(), p.case_name) == cases.end()) cases.push_back(p.case_name);
  }
  auto index = [](const std::vector<std::string>& v, const std::string& s) {
    return std::size_t(std::find(v.begin(), v.end(), s) - v.begin());
  };
  int legend_w = 0;
  for (const auto& v : {routes, cases})
    for (const auto& s : v) {
      int base = 0;
      legend_w = std::max(legend_w, cv::getTextSize(s.empty() ? "(no case)" : s, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &base).width);
    }
  const int left = 95, top = 60, bottom = 70, right = legend_w + 70;
  const int W = pl.width, H = pl.height, pw = W - left - right, ph = H - top - bottom;
  if (pw < 100 || ph < 100) throw InputError("pareto plot: " + std::to_string(W) + " x " + std::to_string(H) + " px is too small");
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double s) { return left + int(std::lround((std::log10(s) - lx0) / (lx1 - lx0) * pw)); };
  auto py = [&](double e) { return top + int(std::lround((ly1 - std::log10(e)) / (ly1 - ly0) * ph)); };
  // Grid: decades dark, 2..9 light; labels at the decades (seconds as numbers, errors in percent).
  for (int k = xt.front(); k <= xt.back(); ++k) {
    for (int m = 2; m <= 9 && k < xt.back(); ++m) {
      const int x = px(m * std::pow(10.0, k));
      cv::line(img, {x, top}, {x, top + ph}, {242, 242, 242}, 1);
      cv::line(img, {x, top + ph}, {x, top + ph + 3}, {0, 0, 0}, 1);
    }
    const int x = px(std::pow(10.0, k));
    cv::line(img, {x, top}, {x, top + ph}, {215, 215, 215}, 1);
    cv::line(img, {x, top + ph}, {x, top + ph + 7}, {0, 0, 0}, 1);
    draw::text(img, draw::compact(std::pow(10.0, k)), {x, top + ph + 25}, 0.55, draw::Align::kCentre);
  }
  for (int k = yt.front(); k <= yt.back(); ++k) {
    for (int m = 2; m <= 9 && k < yt.back(); ++m) {
      const int y = py(m * std::pow(10.0, k));
      cv::line(img, {left, y}, {left + pw, y}, {242, 242, 242}, 1);
      cv::line(img, {left - 3, y}, {left, y}, {0, 0, 0}, 1);
    }
    const int y = py(std::pow(10.0, k));
    cv::line(img, {left, y}, {left + pw, y}, {215, 215, 215}, 1);
    cv::line(img, {left - 7, y}, {left, y}, {0, 0, 0}, 1);
    draw::text(img, percent(std::pow(10.0, k)), {left - 10, y + 6}, 0.5, draw::Align::kRight);
  }
  draw::text(img, pl.x_label + " (log)", {left + pw / 2, H - 20}, 0.6, draw::Align::kCentre);
  draw::vertical_text(img, pl.y_label + " (log)", {18, top + ph / 2}, 0.6);
  // Accuracy classes: dashed horizontals labelled at the right end.
  for (double c : pl.classes) {
    const int y = py(c);
    for (int x = left; x < left + pw; x += 12) cv::line(img, {x, y}, {std::min(x + 6, left + pw), y}, {90, 90, 90}, 1);
    draw::text(img, percent(c), {left + pw - 4, y - 5}, 0.5, draw::Align::kRight, {90, 90, 90});
  }
  // Pareto front of the main case: a step line (the best error reachable within a given time).
  const std::string fc = pl.front_case.empty() ? pts.front().case_name : pl.front_case;
  std::vector<ParetoPoint> sub;
  for (const auto& p : pts)
    if (p.case_name == fc) sub.push_back(p);
  if (sub.size() >= 2) {
    const auto front = pareto_front(sub);
    std::vector<cv::Point> line;
    for (std::size_t i = 0; i < front.size(); ++i) {
      const auto& p = sub[front[i]];
      if (i > 0) line.push_back({px(p.seconds), py(sub[front[i - 1]].error)});
      line.push_back({px(p.seconds), py(p.error)});
    }
    line.push_back({left + pw, line.back().y});
    cv::polylines(img, line, false, {150, 150, 150}, 2, cv::LINE_AA);
  }
  // Labels of the front points (particles, tolerance), below-left of the marker; a label that would
  // overlap one already drawn is left out.
  if (sub.size() >= 2) {
    std::vector<cv::Rect> used;
    for (std::size_t i : pareto_front(sub)) {
      if (sub[i].label.empty()) continue;
      int base = 0;
      const cv::Size sz = cv::getTextSize(sub[i].label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base);
      const cv::Point at{px(sub[i].seconds) - 10, py(sub[i].error) + 24};
      const cv::Rect box(at.x - sz.width - 2, at.y - sz.height - 2, sz.width + 4, sz.height + base + 4);
      if (std::any_of(used.begin(), used.end(), [&](const cv::Rect& u) { return (u & box).area() > 0; })) continue;
      used.push_back(box);
      draw::text(img, sub[i].label, at, 0.45, draw::Align::kRight, {70, 70, 70});
    }
  }
  for (const auto& p : pts)
    marker(img, {px(p.seconds), py(p.error)}, index(routes, p.route), draw::series_colour(index(cases, p.case_name)));
  cv::rectangle(img, cv::Rect(left, top, pw, ph), {0, 0, 0}, 1);
  // Legend right of the plot: routes (shapes, grey) then cases (colours), then the front.
  int lx = left + pw + 20, ly = top + 10;
  draw::text(img, "route", {lx, ly}, 0.55, draw::Align::kLeft, {0, 0, 0}, 2);
  for (std::size_t k = 0; k < routes.size(); ++k) {
    ly += 24;
    marker(img, {lx + 8, ly - 5}, k, {170, 170, 170});
    draw::text(img, routes[k], {lx + 24, ly}, 0.5);
  }
  ly += 40;
  draw::text(img, "case", {lx, ly}, 0.55, draw::Align::kLeft, {0, 0, 0}, 2);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    ly += 24;
    cv::rectangle(img, cv::Rect(lx + 2, ly - 11, 12, 12), draw::series_colour(k), cv::FILLED);
    draw::text(img, cases[k].empty() ? "(no case)" : cases[k], {lx + 24, ly}, 0.5);
  }
  if (sub.size() >= 2) {
    ly += 40;
    cv::line(img, {lx, ly - 5}, {lx + 16, ly - 5}, {150, 150, 150}, 2, cv::LINE_AA);
    draw::text(img, "front: " + (fc.empty() ? std::string("all") : fc), {lx + 24, ly}, 0.5);
  }
  draw::text(img, pl.title, {left, 38}, 0.65, draw::Align::kLeft, {0, 0, 0}, 2);
  draw::write_png(png, img);
}

}  // namespace tbc::post
