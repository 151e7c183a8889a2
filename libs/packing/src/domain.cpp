// Rectangle, layered and mask domains.
#include "tbc/packing/domain.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>

#include "tbc/core/errors.hpp"

namespace tbc {

double Domain::label_purity(double, double, double, std::uint8_t) const { return 1.0; }

double Domain::interface_distance(double, double, double) const {
  throw InputError(info().kind + " domain: the distance to its interfaces is not known (interface curves or a label mask with two materials only)");
}

namespace {

void check_size(double width, double height) {
  if (!(width > 0) || !(height > 0) || !std::isfinite(width) || !std::isfinite(height))
    throw InputError("domain size " + std::to_string(width) + " x " + std::to_string(height) +
                     " m; expected positive finite --width and --height in metres");
}

class RectangleDomain final : public Domain {
 public:
  RectangleDomain(double w, double h, std::uint8_t label) : w_(w), h_(h), label_(label) {}
  double width() const override { return w_; }
  double height() const override { return h_; }
  std::uint8_t label_at(double x, double y) const override {
    return (x >= 0 && x <= w_ && y >= 0 && y <= h_) ? label_ : std::uint8_t(kPore);
  }
  double material_area() const override { return w_ * h_; }
  DomainInfo info() const override {
    std::ostringstream d;
    d << "rectangle " << w_ << " x " << h_ << " m, label " << int(label_) << " (" << layer_name(label_) << ")";
    return {"rectangle", d.str(), 0, w_, 0, h_, material_area()};
  }

 private:
  double w_, h_;
  std::uint8_t label_;
};

class LayeredDomain final : public Domain {
 public:
  LayeredDomain(double w, double h, std::vector<InterfaceCurve> c, std::vector<std::uint8_t> l)
      : w_(w), h_(h), curves_(std::move(c)), labels_(std::move(l)) {}
  double width() const override { return w_; }
  double height() const override { return h_; }
  std::uint8_t label_at(double x, double y) const override {
    if (x < 0 || x > w_ || y < 0 || y > h_) return kPore;
    std::size_t k = 0;
    while (k < curves_.size() && y > curves_[k].y_at(x)) ++k;
    return labels_[k];
  }
  double material_area() const override { return w_ * h_; }
  double label_purity(double x, double y, double r, std::uint8_t label) const override {
    // Sample the disc on a polar-free 9x9 grid: cheap and accurate to about 1 %.
    int inside = 0, same = 0;
    for (int a = -4; a <= 4; ++a)
      for (int b = -4; b <= 4; ++b) {
        const double dx = a * r / 4.5, dy = b * r / 4.5;
        if (dx * dx + dy * dy > r * r) continue;
        ++inside;
        same += label_at(x + dx, y + dy) == label;
      }
    return inside ? double(same) / inside : 1.0;
  }
  bool has_interface_distance() const override { return !curves_.empty(); }
  double interface_distance(double x, double y, double reach) const override {
    double d = reach;
    for (const auto& c : curves_) d = std::min(d, c.distance(x, y, d));
    return d;
  }
  DomainInfo info() const override {
    std::ostringstream d;
    d << "layered " << w_ << " x " << h_ << " m; labels bottom to top";
    for (std::size_t k = 0; k < labels_.size(); ++k) {
      d << " " << layer_name(labels_[k]);
      if (k < curves_.size()) d << " | " << curves_[k].describe() << " |";
    }
    return {"layered", d.str(), 0, w_, 0, h_, material_area()};
  }

 private:
  double w_, h_;
  std::vector<InterfaceCurve> curves_;
  std::vector<std::uint8_t> labels_;
};

class MaskDomain final : public Domain {
 public:
  explicit MaskDomain(LabelMask m) : m_(std::move(m)) {}
  double width() const override { return m_.width() * m_.pixel_size; }
  double height() const override { return m_.height() * m_.pixel_size; }
  std::uint8_t label_at(double x, double y) const override { return m_.label_at(x, y); }
  double material_area() const override {
    return cv::countNonZero(m_.labels) * m_.pixel_size * m_.pixel_size;
  }
  double label_purity(double x, double y, double r, std::uint8_t label) const override {
    // Count the pixels whose centres lie in the disc; a disc smaller than a pixel is pure.
    const double p = m_.pixel_size;
    const int c0 = int(std::floor((x - r) / p)), c1 = int(std::floor((x + r) / p));
    const int r0 = int(std::floor((y - r) / p)), r1 = int(std::floor((y + r) / p));
    int inside = 0, same = 0;
    for (int c = c0; c <= c1; ++c)
      for (int rr = r0; rr <= r1; ++rr) {
        const double px = (c + 0.5) * p - x, py = (rr + 0.5) * p - y;
        if (px * px + py * py > r * r) continue;
        ++inside;
        same += label_at((c + 0.5) * p, (rr + 0.5) * p) == label;
      }
    return inside ? double(same) / inside : 1.0;
  }
  /// True where two different materials touch somewhere in the mask (the field is built on the
  /// first call, so that a uniform packing never pays for it).
  bool has_interface_distance() const override { return field().interfaces > 0; }
  double interface_distance(double x, double y, double) const override {
    const auto& f = field();
    if (f.interfaces == 0)
      throw InputError(m_.source + ": no two different materials touch in this mask (BC/TGO, TGO/TC or BC/TC pixels side "
                       "by side): it has no interface to measure a distance to");
    return f.at(x, y);
  }
  DomainInfo info() const override {
    std::ostringstream d;
    d << "mask " << m_.source << " (" << m_.width() << " x " << m_.height() << " px, pixel " << m_.pixel_size << " m)";
    return {"mask", d.str(), 0, width(), 0, height(), material_area()};
  }

 private:
  const InterfaceDistanceField& field() const {
    std::call_once(field_once_, [this] { field_ = interface_distance_field(m_); });
    return field_;
  }
  LabelMask m_;
  mutable std::once_flag field_once_;
  mutable InterfaceDistanceField field_;
};

}  // namespace

double mean_layer_thickness(const Domain& domain, std::uint8_t label) {
  constexpr int kColumns = 96, kRows = 2048;
  const double dy = domain.height() / kRows;
  double sum = 0;
  int columns = 0;
  for (int c = 0; c < kColumns; ++c) {
    const double x = (c + 0.5) * domain.width() / kColumns;
    int hits = 0;
    for (int r = 0; r < kRows; ++r) hits += domain.label_at(x, (r + 0.5) * dy) == label;
    if (hits == 0) continue;
    sum += hits * dy;
    ++columns;
  }
  return columns ? sum / columns : 0.0;
}

double InterfaceCurve::y_at(double x) const {
  return y0 + amplitude * std::cos(2 * std::numbers::pi * x / wavelength + phase);
}

double InterfaceCurve::distance(double x, double y, double reach) const {
  // The nearest curve point lies within the vertical distance v of x and, if nearer than `reach`,
  // within reach of it: sample that window, then refine the best sample by Newton steps on
  // d/dx' [(x' - x)^2 + (f(x') - y)^2] = 0, kept inside the sample's bracket.
  const double k = 2 * std::numbers::pi / wavelength;
  const double v = std::abs(y_at(x) - y), half = std::min(v, reach);
  if (half <= 0) return 0;
  auto d2 = [&](double t) {
    const double dy = y_at(t) - y;
    return (t - x) * (t - x) + dy * dy;
  };
  const int samples = int(std::clamp(std::ceil(2 * half / std::min(wavelength / 256, half / 16)), 8.0, 1024.0));
  const double h = 2 * half / samples;
  double best = x, best_d2 = v * v;
  for (int i = 0; i <= samples; ++i) {
    const double t = x - half + i * h, q = d2(t);
    if (q < best_d2) best = t, best_d2 = q;
  }
  double t = best;
  for (int it = 0; it < 8; ++it) {
    const double ph = k * t + phase, f = y_at(t) - y, fp = -amplitude * k * std::sin(ph), fpp = -amplitude * k * k * std::cos(ph);
    const double g = (t - x) + f * fp, gp = 1 + fp * fp + f * fpp;
    if (!(gp > 0)) break;
    const double next = std::clamp(t - g / gp, best - h, best + h);
    if (std::abs(next - t) < 1e-15 * wavelength) break;
    t = next;
  }
  return std::sqrt(std::min(best_d2, d2(t)));
}

std::string InterfaceCurve::describe() const {
  std::ostringstream d;
  d << "y = " << y0 << " + " << amplitude << " cos(2 pi x / " << wavelength << " + " << phase << ")";
  return d.str();
}

std::unique_ptr<Domain> make_rectangle_domain(double width, double height, std::uint8_t label) {
  check_size(width, height);
  layer_name(label);  // throws for unknown labels
  if (label == kPore) throw InputError("rectangle label 0 is a pore; expected 1 (BC), 2 (TGO) or 3 (TC)");
  return std::make_unique<RectangleDomain>(width, height, label);
}

std::unique_ptr<Domain> make_layered_domain(double width, double height, std::vector<InterfaceCurve> curves,
                                            std::vector<std::uint8_t> labels) {
  check_size(width, height);
  if (labels.size() != curves.size() + 1)
    throw InputError("layered domain: " + std::to_string(curves.size()) + " interfaces need " +
                     std::to_string(curves.size() + 1) + " layer labels, got " + std::to_string(labels.size()));
  for (auto l : labels) {
    layer_name(l);
    if (l == kPore) throw InputError("layered domain: layer label 0 is a pore; expected 1, 2 or 3");
  }
  // Each curve finite and crossing the box; the curves bottom to top, never touching or crossing
  // (label_at counts the curves below a point: curves out of order would make a layer vanish).
  // Tested on a grid of 4096 points per wavelength-resolved width, which resolves every curve.
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const InterfaceCurve& c = curves[k];
    const std::string name = "interface " + std::to_string(k + 1) + " of " + std::to_string(curves.size()) + " (" + c.describe() + ")";
    if (!std::isfinite(c.y0) || !std::isfinite(c.amplitude) || !std::isfinite(c.phase) || !std::isfinite(c.wavelength))
      throw InputError(name + ": Y0, AMPLITUDE, WAVELENGTH and PHASE must be finite numbers (m, rad)");
    if (!(c.wavelength > 0)) throw InputError("interface '" + c.describe() + "': wavelength must be > 0 (m)");
    if (c.y0 + std::abs(c.amplitude) <= 0 || c.y0 - std::abs(c.amplitude) >= height) {
      std::ostringstream m;
      m << name << ": lies wholly outside the domain's height 0 .. " << height << " m; expected Y0 +- AMPLITUDE to cross it";
      throw InputError(m.str());
    }
  }
  for (std::size_t k = 0; k + 1 < curves.size(); ++k) {
    const InterfaceCurve &a = curves[k], &b = curves[k + 1];
    const double periods = width / std::min(a.wavelength, b.wavelength);
    const std::size_t samples = std::size_t(std::clamp(periods * 64, 4096.0, 1e6));
    for (std::size_t i = 0; i <= samples; ++i) {
      const double x = width * double(i) / double(samples);
      if (!(b.y_at(x) > a.y_at(x))) {
        std::ostringstream m;
        m << "interfaces " << k + 1 << " and " << k + 2 << " (" << a.describe() << "; " << b.describe()
          << ") meet or cross at x = " << x << " m (y = " << a.y_at(x) << " and " << b.y_at(x)
          << " m): the layer between them would vanish; give the interfaces bottom to top, apart everywhere";
        throw InputError(m.str());
      }
    }
  }
  return std::make_unique<LayeredDomain>(width, height, std::move(curves), std::move(labels));
}

std::unique_ptr<Domain> make_reference_cell_domain() {
  const double um = 1e-6;
  return make_layered_domain(12 * um, 36 * um, {{16 * um, 5 * um, 12 * um, 0}, {21 * um, 5 * um, 12 * um, 0}},
                             {kBondCoat, kOxide, kTopCoat});
}

std::unique_ptr<Domain> make_mask_domain(LabelMask mask) { return std::make_unique<MaskDomain>(std::move(mask)); }

InterfaceCurve parse_interface_curve(const std::string& text, const std::string& flag) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(flag + " '" + text + "': '" + item + "' is not a number; expected Y0:AMPLITUDE:WAVELENGTH[:PHASE] in metres");
    }
  }
  if (v.size() < 3 || v.size() > 4)
    throw InputError(flag + " '" + text + "': expected Y0:AMPLITUDE:WAVELENGTH[:PHASE] (3 or 4 numbers)");
  return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 0.0};
}

}  // namespace tbc
