// Field maps: world [m] -> pixel transform, discs drawn with sub-pixel precision (cv::circle
// shift), a robust colour range (0.5/99.5 percentiles, symmetric about 0 for signed quantities),
// interfaces by a per-column least-misclassification split, axes and a colour bar.
#include "tbc/post/field_map.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/post/fields.hpp"
#include "tbc/post/halo.hpp"
#include "draw.hpp"

namespace tbc::post {

std::vector<std::vector<std::array<double, 2>>> layer_interfaces(const std::vector<double>& x, const std::vector<double>& y,
                                                                 const std::vector<std::uint8_t>& layer, int bins) {
  std::vector<std::vector<std::array<double, 2>>> lines;
  if (x.empty()) return lines;
  const auto [xmn, xmx] = std::minmax_element(x.begin(), x.end());
  const double x0 = *xmn, w = std::max(*xmx - x0, 1e-300);
  const std::uint8_t lmax = *std::max_element(layer.begin(), layer.end());
  std::vector<std::vector<std::pair<double, std::uint8_t>>> col(bins);
  for (std::size_t i = 0; i < x.size(); ++i)
    col[std::min(bins - 1, int((x[i] - x0) / w * bins))].push_back({y[i], layer[i]});
  for (auto& c : col) std::sort(c.begin(), c.end());
  for (std::uint8_t a = 1; a < lmax; ++a) {
    std::vector<std::array<double, 2>> line;
    for (int b = 0; b < bins; ++b) {
      // Split height minimising (labels <= a above) + (labels > a below), over this column.
      const auto& c = col[b];
      std::size_t above_low = 0, below_high = 0, n_low = 0;
      for (const auto& [yy, l] : c) n_low += (l != 0 && l <= a);
      if (n_low == 0 || n_low == c.size()) continue;
      above_low = n_low;
      std::size_t best = above_low, best_i = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (c[i].second <= a) --above_low;
        else ++below_high;
        if (above_low + below_high < best) best = above_low + below_high, best_i = i + 1;
      }
      if (best_i == 0 || best_i >= c.size()) continue;
      line.push_back({x0 + (b + 0.5) * w / bins, 0.5 * (c[best_i - 1].first + c[best_i].first)});
    }
    if (line.size() >= 2) lines.push_back(std::move(line));
  }
  return lines;
}

namespace {
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const auto k = std::size_t(std::clamp(p, 0.0, 1.0) * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}
}  // namespace

MapInfo write_field_map(const std::filesystem::path& png, const ResultsFile& res, std::size_t k, const MapOptions& o) {
  const ResultsParticles& p = res.particles();
  FieldValues f = field(res, k, o.field);
  if (o.halo_radius > 0) {
    if (!(o.field == "sxx" || o.field == "syy" || o.field == "sxy"))
      throw InputError("--halo: only sxx, syy, sxy can be smoothed, not '" + o.field + "'");
    HaloOptions ho;
    ho.radius = o.halo_radius;
    const auto h = halo_stress(p.x, p.y, p.radius, res.layer(k), res.read_field(k, "sxx"), res.read_field(k, "syy"),
                               res.read_field(k, "sxy"), ho);
    f.values = o.field == "sxx" ? h.xx : o.field == "syy" ? h.yy : h.xy;
  }
  const auto layer = res.layer(k);
  // World box: the zoom, or the discs' extent.
  double X0 = 1e300, Y0 = 1e300, X1 = -1e300, Y1 = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    X0 = std::min(X0, p.x[i] - p.radius[i]), X1 = std::max(X1, p.x[i] + p.radius[i]),
    Y0 = std::min(Y0, p.y[i] - p.radius[i]), Y1 = std::max(Y1, p.y[i] + p.radius[i]);
  if (o.zoom) {
    const auto& z = *o.zoom;
    if (!(z[2] > z[0] && z[3] > z[1])) throw InputError("--zoom: expected x0,y0,x1,y1 with x1 > x0 and y1 > y0 (um)");
    if (z[2] < X0 || z[0] > X1 || z[3] < Y0 || z[1] > Y1) throw InputError("--zoom: the box lies outside the packing");
    X0 = z[0], Y0 = z[1], X1 = z[2], Y1 = z[3];
  }
  const double s = std::min(o.max_width / (X1 - X0), o.max_height / (Y1 - Y0));  // px per m
  const int pw = std::max(1, int(std::lround((X1 - X0) * s))), ph = std::max(1, int(std::lround((Y1 - Y0) * s)));
  const int left = 80, right = 150, bottom = 70;
  const int W = left + std::max(pw, 360) + right;
  // Title: field and cycle point, then frame, time and temperature; on two lines where one would
  // not fit the picture's width (a tall cell gives a narrow picture).
  const FrameInfo& fi = res.frame_info(k);
  std::string head = o.field + (o.halo_radius > 0 ? " halo" : "");
  if (!o.title_suffix.empty()) head += " " + o.title_suffix;
  if (o.cracks) head += " + cracks";
  std::ostringstream when;
  when << "frame " << k << ", t = " << draw::compact(fi.time) << " s";
  if (fi.time >= 7200) when << " (" << draw::compact(std::round(fi.time / 36.0) / 100.0) << " h)";
  if (fi.temperature) when << ", T = " << draw::compact(*fi.temperature) << " C";
  constexpr double kTitleScale = 0.7;
  int base = 0;
  const std::string one_line = head + "  " + when.str();
  const bool two_lines =
      cv::getTextSize(one_line, cv::FONT_HERSHEY_SIMPLEX, kTitleScale, 2, &base).width > W - left - 10;
  const int top = two_lines ? 88 : 60;
  const int H = top + std::max(ph, 300) + bottom;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(left, top, pw, ph);
  constexpr int kShift = 4;  // 1/16 px precision
  auto to_px = [&](double x, double y) {
    return cv::Point(int(std::lround((left + (x - X0) * s) * (1 << kShift))), int(std::lround((top + (Y1 - y) * s) * (1 << kShift))));
  };
  // Colour range in display units.
  MapInfo info;
  info.unit = f.display_unit;
  std::vector<double> shown;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i] >= X0 && p.x[i] <= X1 && p.y[i] >= Y0 && p.y[i] <= Y1) shown.push_back(f.values[i] * f.display_scale);
  // simulate never writes NaN or Inf (a run stops on one): a map of such values would draw them in
  // some colour under a range of "-nan .. nan". Refused, naming the field and the frame.
  {
    const auto bad = std::count_if(shown.begin(), shown.end(), [](double v) { return !std::isfinite(v); });
    if (bad > 0)
      throw NumericalError(res.path().string() + ": frame " + std::to_string(k) + ", field '" + o.field + "': " +
                           std::to_string(bad) + " of the " + std::to_string(shown.size()) +
                           " values shown are NaN or Inf; nothing drawn");
  }
  if (o.range) {
    info.vmin = (*o.range)[0], info.vmax = (*o.range)[1];
    if (!(info.vmax > info.vmin)) throw InputError("--range: expected lo,hi with hi > lo (" + f.display_unit + ")");
  } else if (f.signed_quantity) {
    const double a = std::max(std::abs(percentile(shown, 0.005)), std::abs(percentile(shown, 0.995)));
    info.vmin = -a, info.vmax = a;
    if (percentile(shown, 0.005) >= 0) info.vmin = 0;  // all of one sign: a sequential range
    if (percentile(shown, 0.995) <= 0) info.vmax = 0;
  } else {
    info.vmin = 0, info.vmax = percentile(shown, 0.995);
  }
  if (!(info.vmax > info.vmin)) info.vmax = info.vmin + 1e-12 + std::abs(info.vmin) * 1e-6;
  const bool diverging = info.vmin < 0 && info.vmax > 0;
  // Discs, clipped to the plot area.
  {
    cv::Mat canvas(img.size(), img.type(), cv::Scalar(235, 235, 235));
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.x[i] + p.radius[i] < X0 || p.x[i] - p.radius[i] > X1 || p.y[i] + p.radius[i] < Y0 || p.y[i] - p.radius[i] > Y1) continue;
      const double t = (f.values[i] * f.display_scale - info.vmin) / (info.vmax - info.vmin);
      cv::circle(canvas, to_px(p.x[i], p.y[i]), std::max(1 << kShift, int(p.radius[i] * s * (1 << kShift))), draw::colour(t, diverging),
                 cv::FILLED, cv::LINE_AA, kShift);
      ++info.discs;
    }
    if (o.interfaces)
      for (const auto& line : layer_interfaces(p.x, p.y, layer, std::clamp(int(std::sqrt(double(p.size())) / 2), 8, 200))) {
        std::vector<cv::Point> pts;
        for (const auto& q : line) pts.push_back(to_px(q[0], q[1]));
        cv::polylines(canvas, pts, false, {0, 0, 0}, 2, cv::LINE_AA, kShift);
      }
    if (o.cracks) {
      const Packing& pk = *o.cracks;
      const auto names = res.bond_fields(k);
      if (std::find(names.begin(), names.end(), "bond_broken") == names.end())
        throw InputError(res.path().string() + ": frame " + std::to_string(k) +
                         " has no per-bond field 'bond_broken' (a run without [effects.bond_failure]): no cracks to draw");
      const auto broken = res.read_bond_field(k, "bond_broken");
      if (broken.size() != pk.bonds())
        throw InputError(res.path().string() + ": frame " + std::to_string(k) + ": bond_broken has " + std::to_string(broken.size()) +
                         " values, but the packing has " + std::to_string(pk.bonds()) + " bonds: not the packing of this run");
      for (std::size_t b = 0; b < pk.bonds(); ++b) {
        if (!(broken[b] >= 0.5)) continue;
        const auto i = std::size_t(pk.bond_i[b]), j = std::size_t(pk.bond_j[b]);
        if (i >= p.size() || j >= p.size())
          throw InputError(res.path().string() + ": the packing's bond " + std::to_string(b) + " joins particle " + std::to_string(std::max(i, j)) +
                           ", but the results hold " + std::to_string(p.size()) + " particles: not the packing of this run");
        const double mx = 0.5 * (p.x[i] + p.x[j]), my = 0.5 * (p.y[i] + p.y[j]);
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], d = std::hypot(dx, dy);
        if (!(d > 0)) continue;
        const double half = 0.5 * (p.radius[i] + p.radius[j]);  // half the mean diameter
        const double nx = -dy / d * half, ny = dx / d * half;
        cv::line(canvas, to_px(mx - nx, my - ny), to_px(mx + nx, my + ny), {0, 0, 0}, 2, cv::LINE_AA, kShift);
        ++info.cracks;
      }
    }
    canvas(area).copyTo(img(area));
  }
  cv::rectangle(img, area, {0, 0, 0}, 1);
  // Axes in um.
  for (double t : draw::nice_ticks(X0 * 1e6, X1 * 1e6, std::max(2, pw / 110))) {
    const int x = left + int(std::lround((t * 1e-6 - X0) * s));
    cv::line(img, {x, top + ph}, {x, top + ph + 6}, {0, 0, 0}, 1);
    draw::text(img, draw::compact(t), {x, top + ph + 24}, 0.55, draw::Align::kCentre);
  }
  draw::text(img, "x [um]", {left + pw / 2, top + ph + 55}, 0.6, draw::Align::kCentre);
  for (double t : draw::nice_ticks(Y0 * 1e6, Y1 * 1e6, std::max(2, ph / 90))) {
    const int y = top + int(std::lround((Y1 - t * 1e-6) * s));
    cv::line(img, {left - 6, y}, {left, y}, {0, 0, 0}, 1);
    draw::text(img, draw::compact(t), {left - 9, y + 6}, 0.55, draw::Align::kRight);
  }
  draw::vertical_text(img, "y [um]", {18, top + ph / 2}, 0.6);
  // Colour bar.
  const int bx = left + pw + 30, bw = 22, by = top, bh = std::max(ph, 300) - 10;
  for (int j = 0; j < bh; ++j)
    cv::line(img, {bx, by + j}, {bx + bw, by + j}, draw::colour(1.0 - double(j) / (bh - 1), diverging), 1);
  cv::rectangle(img, cv::Rect(bx, by, bw, bh), {0, 0, 0}, 1);
  for (double t : draw::nice_ticks(info.vmin, info.vmax, 6)) {
    const int y = by + int(std::lround((info.vmax - t) / (info.vmax - info.vmin) * (bh - 1)));
    cv::line(img, {bx + bw, y}, {bx + bw + 5, y}, {0, 0, 0}, 1);
    draw::text(img, draw::compact(t), {bx + bw + 8, y + 5}, 0.5);
  }
  draw::vertical_text(img, o.field + (o.halo_radius > 0 ? " (halo)" : "") + " [" + f.display_unit + "]", {bx + bw + 68, by + bh / 2}, 0.6);
  if (two_lines) {  // from the left edge of the picture, so that a narrow one holds the longer line
    draw::text(img, head, {left / 2, 34}, kTitleScale, draw::Align::kLeft, {0, 0, 0}, 2);
    draw::text(img, when.str(), {left / 2, 64}, 0.6, draw::Align::kLeft, {0, 0, 0}, 1);
  } else {
    draw::text(img, one_line, {left, 38}, kTitleScale, draw::Align::kLeft, {0, 0, 0}, 2);
  }
  draw::write_png(png, img);
  info.width = W, info.height = H;
  return info;
}

}  // namespace tbc::post
