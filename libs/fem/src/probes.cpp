// Probe histories from CalculiX integration-point output (probes.hpp): per element a polynomial
// through its in-plane integration points (the expanded 3D element repeats each in-plane point
// through the thickness; those are averaged first), evaluated at the probe; then the mean over the
// probe's elements. Also the fem_probes JSON and the mesh-convergence table.
#include "tbc/fem/probes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "tbc/core/errors.hpp"

namespace tbc::fem {
namespace {

struct IpValues {
  double x, y;
  std::vector<double> s;  // sxx, syy, szz, sxy
  int count;
};

/// Solves the least-squares problem A c = b (rows x cols, rows >= cols) by normal equations with
/// partial pivoting; the basis is centred and scaled, so the system is well conditioned.
std::vector<double> least_squares(const std::vector<std::vector<double>>& A, const std::vector<double>& b) {
  const std::size_t n = A[0].size();
  std::vector<std::vector<double>> M(n, std::vector<double>(n + 1, 0.0));
  for (std::size_t r = 0; r < A.size(); ++r)
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) M[i][j] += A[r][i] * A[r][j];
      M[i][n] += A[r][i] * b[r];
    }
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(M[r][c]) > std::abs(M[p][c])) p = r;
    std::swap(M[c], M[p]);
    if (std::abs(M[c][c]) < 1e-14) throw NumericalError("probe interpolation: singular integration-point fit");
    for (std::size_t r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = M[r][c] / M[c][c];
      for (std::size_t j = c; j <= n; ++j) M[r][j] -= f * M[c][j];
    }
  }
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = M[i][n] / M[i][i];
  return x;
}

/// Basis at scaled coordinates: bilinear (4 points) or biquadratic (9 points).
std::vector<double> basis(double u, double v, std::size_t points) {
  if (points >= 9) return {1, u, v, u * v, u * u, v * v, u * u * v, u * v * v, u * u * v * v};
  if (points >= 4) return {1, u, v, u * v};
  return {1};
}

/// In-plane points of one element from a COORD block, repeated points through the thickness merged.
/// Returns for each raw row the index of its merged point.
std::vector<std::size_t> merge_points(const std::vector<const std::vector<double>*>& rows, std::vector<IpValues>& pts) {
  std::vector<std::size_t> index;
  double scale = 0;
  for (const auto* r : rows) scale = std::max({scale, std::abs((*r)[2]), std::abs((*r)[3])});
  const double tol = 1e-9 * std::max(scale, 1e-30);
  for (const auto* r : rows) {
    const double x = (*r)[2], y = (*r)[3];
    std::size_t k = 0;
    while (k < pts.size() && (std::abs(pts[k].x - x) > tol || std::abs(pts[k].y - y) > tol)) ++k;
    if (k == pts.size()) pts.push_back({x, y, {}, 0});
    index.push_back(k);
  }
  return index;
}

}  // namespace

// ---
std::vector<Probe> reference_probes() {
  const double um = 1e-6;
  return {{"P1", 0, 20.7 * um}, {"P2", 6 * um, 10.7 * um}, {"P3", 0, 23.5 * um},
          {"P4", 6 * um, 13.5 * um}, {"P5", 0, 26.3 * um}, {"P6", 6 * um, 16.3 * um}};
}

// ---
std::vector<Probe> parse_probes(const std::string& text, const std::string& flag) {
  std::vector<Probe> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "reference") {
      for (const auto& r : reference_probes()) {
        for (const auto& p : out)
          if (p.name == r.name) throw InputError(flag + ": probe name '" + r.name + "' given twice");
        out.push_back(r);
      }
      continue;
    }
    std::istringstream is(item);
    std::string name, xs, ys;
    std::getline(is, name, ':');
    std::getline(is, xs, ':');
    std::getline(is, ys, ':');
    char* e1 = nullptr;
    char* e2 = nullptr;
    const double x = std::strtod(xs.c_str(), &e1), y = std::strtod(ys.c_str(), &e2);
    const bool name_ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    if (!name_ok || xs.empty() || ys.empty() || *e1 || *e2 || !std::isfinite(x) || !std::isfinite(y) || !is.eof())
      throw InputError(flag + " '" + item + "': expected NAME:X:Y (letters, digits or _; metres), e.g. P1:0:20.7e-6, or 'reference'");
    for (const auto& p : out)
      if (p.name == name) throw InputError(flag + ": probe name '" + name + "' given twice");
    out.push_back({name, x, y});
  }
  if (out.empty()) throw InputError(flag + ": no probes given");
  return out;
}

// ---
double von_mises(double sxx, double syy, double szz, double sxy) {
  const double d = (sxx - syy) * (sxx - syy) + (syy - szz) * (syy - szz) + (szz - sxx) * (szz - sxx);
  return std::sqrt(0.5 * d + 3 * sxy * sxy);
}

// ---
std::vector<ProbeHistory> probe_histories(const CcxDat& dat, const std::vector<Probe>& probes_si, double length_unit,
                                          double stress_unit) {
  // Work in the deck's length unit; convert the probe positions in and the stresses out.
  std::vector<Probe> probes = probes_si;
  for (auto& q : probes) q.x /= length_unit, q.y /= length_unit;
  std::vector<ProbeHistory> out;
  for (const auto& p : probes) {
    std::string set = "PROBE_" + p.name;
    std::transform(set.begin(), set.end(), set.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    const auto coord = dat.find("COORD", set);
    const auto stress = dat.find("S", set);
    if (coord.empty() || stress.empty())
      throw InputError(dat.source + ": no stress and coordinate output for set " + set + " (probe " + p.name +
                       "); was the deck written with this probe?");
    // Element -> its coordinate rows (from the first COORD block: a small-strain model does not move them).
    std::map<int, std::vector<const std::vector<double>*>> coords;
    for (const auto& r : coord.front()->rows) {
      if (r.size() < 4) throw InputError(dat.source + ": coordinate row of set " + set + " with fewer than 4 numbers");
      coords[int(r[0])].push_back(&r);
    }
    // Per element: merged points, scaling, and the probe inside (or near) the points' hull.
    struct ElementFit {
      std::vector<IpValues> pts;
      std::vector<std::size_t> index;
      double xc = 0, yc = 0, hx = 1, hy = 1;
    };
    std::map<int, ElementFit> fits;
    for (const auto& [eid, rows] : coords) {
      ElementFit f;
      f.index = merge_points(rows, f.pts);
      double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
      for (const auto& q : f.pts) {
        xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x), ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y);
      }
      f.xc = 0.5 * (xmin + xmax), f.yc = 0.5 * (ymin + ymax);
      f.hx = std::max(0.5 * (xmax - xmin), 1e-30), f.hy = std::max(0.5 * (ymax - ymin), 1e-30);
      // The Gauss points span at most ~0.77 of the element: the probe must lie within ~1.5 of their half-span.
      if (std::abs(p.x - f.xc) > 2 * f.hx || std::abs(p.y - f.yc) > 2 * f.hy) {
        std::ostringstream m;
        m << dat.source << ": probe " << p.name << " (" << p.x * length_unit << ", " << p.y * length_unit << ") m is not in element "
          << eid << " of set " << set << " (integration points around (" << f.xc * length_unit << ", " << f.yc * length_unit
          << ") m); the deck was written for other probes";
        throw InputError(m.str());
      }
      fits[eid] = std::move(f);
    }
    ProbeHistory h;
    h.probe = {p.name, p.x * length_unit, p.y * length_unit};
    h.elements = int(fits.size());
    for (const DatBlock* b : stress) {
      std::map<int, std::vector<const std::vector<double>*>> by_elem;
      for (const auto& r : b->rows) {
        if (r.size() < 6) throw InputError(dat.source + ": stress row of set " + set + " with fewer than 6 numbers");
        by_elem[int(r[0])].push_back(&r);
      }
      std::array<double, 4> mean{0, 0, 0, 0};
      for (auto& [eid, f] : fits) {
        const auto it = by_elem.find(eid);
        if (it == by_elem.end() || it->second.size() != f.index.size())
          throw InputError(dat.source + ": stress output of element " + std::to_string(eid) + " in set " + set +
                           " does not match its coordinate output");
        // Average the values of points repeated through the thickness, then fit each component.
        std::vector<std::array<double, 4>> val(f.pts.size(), {0, 0, 0, 0});
        std::vector<int> cnt(f.pts.size(), 0);
        for (std::size_t i = 0; i < f.index.size(); ++i) {
          const auto& r = *it->second[i];
          const std::array<double, 4> s{r[2], r[3], r[4], r[5]};  // sxx syy szz sxy
          for (int c = 0; c < 4; ++c) val[f.index[i]][c] += s[c];
          ++cnt[f.index[i]];
        }
        std::vector<std::vector<double>> A;
        for (std::size_t k = 0; k < f.pts.size(); ++k) {
          for (int c = 0; c < 4; ++c) val[k][c] /= cnt[k];
          A.push_back(basis((f.pts[k].x - f.xc) / f.hx, (f.pts[k].y - f.yc) / f.hy, f.pts.size()));
        }
        const auto at = basis((p.x - f.xc) / f.hx, (p.y - f.yc) / f.hy, f.pts.size());
        for (int c = 0; c < 4; ++c) {
          std::vector<double> rhs;
          for (const auto& v : val) rhs.push_back(v[c]);
          const auto coef = least_squares(A, rhs);
          double s = 0;
          for (std::size_t j = 0; j < coef.size(); ++j) s += coef[j] * at[j];
          mean[c] += s / double(fits.size());
        }
      }
      // A time printed twice (end of a step) keeps the later block.
      if (!h.time.empty() && std::abs(h.time.back() - b->time) <= 1e-9 * std::max(1.0, b->time)) {
        h.time.pop_back(), h.sxx.pop_back(), h.syy.pop_back(), h.szz.pop_back(), h.sxy.pop_back(), h.von_mises.pop_back();
      }
      for (double& v : mean) v *= stress_unit;
      h.time.push_back(b->time);
      h.sxx.push_back(mean[0]);
      h.syy.push_back(mean[1]);
      h.szz.push_back(mean[2]);
      h.sxy.push_back(mean[3]);
      h.von_mises.push_back(von_mises(mean[0], mean[1], mean[2], mean[3]));
    }
    out.push_back(std::move(h));
  }
  return out;
}

// ---
nlohmann::json probes_to_json(const std::vector<ProbeHistory>& hs, const std::vector<CyclePoint>& points) {
  nlohmann::json probes = nlohmann::json::object();
  for (const auto& h : hs) {
    nlohmann::json j = {{"x", h.probe.x}, {"y", h.probe.y}, {"elements", h.elements},
                        {"history", {{"time", h.time}, {"sigma_xx", h.sxx}, {"sigma_yy", h.syy}, {"sigma_zz", h.szz},
                                     {"sigma_xy", h.sxy}, {"von_mises", h.von_mises}}}};
    for (const auto& cp : points) {
      std::size_t k = 0;
      while (k < h.time.size() && std::abs(h.time[k] - cp.time) > 1e-6) ++k;
      if (k == h.time.size()) {
        std::ostringstream m;
        m << "probe " << h.probe.name << ": no output at cycle point " << cp.name << " (t = " << cp.time << " s)";
        throw InputError(m.str());
      }
      j[cp.name] = {{"time", h.time[k]}, {"sigma_xx", h.sxx[k]}, {"sigma_yy", h.syy[k]}, {"sigma_zz", h.szz[k]},
                    {"sigma_xy", h.sxy[k]}, {"von_mises", h.von_mises[k]}};
    }
    probes[h.probe.name] = std::move(j);
  }
  return probes;
}

// ---
std::vector<double> flat_multilayer_stress(const std::vector<const MaterialTable*>& layers, const std::vector<double>& t,
                                           double T, bool plane_strain) {
  double num = 0, den = 0;
  std::vector<double> E, a;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const double nu = layers[k]->nu(T);
    E.push_back(plane_strain ? layers[k]->E(T) / (1 - nu * nu) : layers[k]->E(T));
    a.push_back((plane_strain ? 1 + nu : 1.0) * layers[k]->thermal_strain(T));
    num += E[k] * a[k] * t[k];
    den += E[k] * t[k];
  }
  const double eps0 = num / den;
  std::vector<double> s;
  for (std::size_t k = 0; k < layers.size(); ++k) s.push_back(E[k] * (eps0 - a[k]));
  return s;
}

// ---
nlohmann::json stress_checks(const std::vector<ProbeHistory>& hs, const std::vector<CyclePoint>& points) {
  double peak = 0;
  nlohmann::json at = nlohmann::json::object();
  for (const auto& h : hs)
    for (std::size_t k = 0; k < h.time.size(); ++k)
      peak = std::max({peak, std::abs(h.sxx[k]), std::abs(h.syy[k]), std::abs(h.szz[k]), std::abs(h.sxy[k])});
  for (const auto& cp : points) {
    double m = 0;
    for (const auto& h : hs)
      for (std::size_t k = 0; k < h.time.size(); ++k)
        if (std::abs(h.time[k] - cp.time) <= 1e-6)
          m = std::max({m, std::abs(h.sxx[k]), std::abs(h.syy[k]), std::abs(h.szz[k]), std::abs(h.sxy[k])});
    at[cp.name] = m;
  }
  nlohmann::json out = {{"peak_abs_stress", peak}, {"max_abs_stress_at", at}};
  if (at.contains("D") && peak > 0) out["residual_ratio_D"] = at["D"].get<double>() / peak;
  return out;
}

// ---
nlohmann::json convergence_json(const std::vector<nlohmann::json>& runs_in, const std::string& key) {
  if (runs_in.size() < 2) throw InputError("mesh convergence needs at least two runs");
  std::vector<nlohmann::json> runs = runs_in;
  for (const auto& r : runs)
    if (!r.contains("model") || !r["model"].is_object() || !r["model"].contains(key) || !r["model"][key].is_number())
      throw InputError("convergence: a fem_probes file lacks a number model." + key);
  std::stable_sort(runs.begin(), runs.end(), [&](const auto& a, const auto& b) {
    return a["model"][key].template get<double>() > b["model"][key].template get<double>();
  });
  const std::vector<std::string> comps = {"sigma_xx", "sigma_yy", "sigma_xy", "von_mises"};
  nlohmann::json out = {{"by", key}, {"values", nlohmann::json::array()}, {"element_sizes", nlohmann::json::array()},
                        {"pairs", nlohmann::json::array()}};
  for (const auto& r : runs) {
    out["values"].push_back(r["model"][key]);
    out["element_sizes"].push_back(r["model"]["element_size"]);
  }
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    const auto& a = runs[i]["probes"];
    const auto& b = runs[i + 1]["probes"];
    nlohmann::json pair = {{"coarse", runs[i]["model"][key]}, {"fine", runs[i + 1]["model"][key]},
                           {"max_rel_change", nlohmann::json::object()}, {"max_change_over_von_mises", nlohmann::json::object()},
                           {"probes", nlohmann::json::object()}};
    for (const auto& [name, pb] : b.items()) {
      if (!a.contains(name)) throw InputError("mesh convergence: probe " + name + " missing in a coarser run");
      for (const auto& [key, v] : pb.items()) {
        // Cycle points are the objects with stresses (A..D); skip x, y, elements, history.
        if (!v.is_object() || !v.contains("sigma_xx") || !v["sigma_xx"].is_number() || !a[name].contains(key)) continue;
        // Floor: 1e-3 of the largest |component| over all probes at this point in the finer run.
        double floor = 0;
        for (const auto& [n2, q] : b.items())
          for (const auto& c : comps) floor = std::max(floor, std::abs(q[key][c].get<double>()));
        floor *= 1e-3;
        // Also against the probe's own von Mises: a small component's change as a share of the
        // stress state there (the component-wise figure exaggerates near-zero components).
        const double vm = std::max({std::abs(v["von_mises"].get<double>()), floor, 1e-30});
        for (const auto& c : comps) {
          const double vf = v[c].get<double>(), vc = a[name][key][c].get<double>();
          const double rel = std::abs(vf - vc) / std::max({std::abs(vf), floor, 1e-30});
          pair["probes"][name][key][c] = rel;
          for (const auto& [field, r] : {std::pair{"max_rel_change", rel}, std::pair{"max_change_over_von_mises", std::abs(vf - vc) / vm}}) {
            auto& slot = pair[field][key];
            slot = slot.is_number() ? std::max(slot.get<double>(), r) : r;
          }
        }
      }
    }
    out["pairs"].push_back(std::move(pair));
  }
  out["finest_pair_max_rel_change"] = out["pairs"].back()["max_rel_change"];
  out["finest_pair_max_change_over_von_mises"] = out["pairs"].back()["max_change_over_von_mises"];
  return out;
}

}  // namespace tbc::fem
