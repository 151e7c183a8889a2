// The thermal-cycle report (report.hpp; docs/formats.md, "Report"). Values at a cycle point come
// from the frame at that time (the nearest one; its time is given and a note added when it is not
// the point's time): probes from their series (means over the probe's layer within its radius,
// with count and scatter), layer extremes from the frame's own fields and layer labels.
#include "tbc/post/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/format.hpp"
#include "tbc/core/packing.hpp"
#include "tbc/core/summary.hpp"
#include "tbc/core/version.hpp"

namespace tbc::post {
namespace {

using nlohmann::json;

const std::vector<std::pair<std::string, std::string>> kComponents = {
    {"sigma_xx", "sxx"}, {"sigma_yy", "syy"}, {"sigma_xy", "sxy"}, {"von_mises", "von_mises"}};

/// Per cycle point, the largest |ours - FEM| of sigma_xx and sigma_yy over the probes, against the
/// FEM's largest |sigma_xx|, |sigma_yy| over the probes at that point; at B and C (everything has
/// relaxed), and at any point whose own scale is below a thousandth of A's (D without creep: the
/// cell is stress-free again), against A's, so that a relaxed state is not judged by its own tiny
/// scale.
json fem_worst(const json& fp, const std::vector<NamedTime>& points) {
  json out = json::object();
  auto scale_at = [&](const std::string& point) {
    double m = 0;
    for (const auto& [n, pj] : fp.items())
      if (pj.contains(point))
        for (const char* c : {"sigma_xx", "sigma_yy"})
          if (pj[point]["fem"][c].is_number()) m = std::max(m, std::abs(pj[point]["fem"][c].get<double>()));
    return m;
  };
  const double scale_A = scale_at("A");
  for (const auto& p : points) {
    const double own = scale_at(p.name);
    const bool relaxed = scale_A > 0 && (p.name == "B" || p.name == "C" || own < 1e-3 * scale_A);
    const double scale = relaxed ? scale_A : own;
    double worst = -1;
    std::string where;
    for (const auto& [n, pj] : fp.items()) {
      if (!pj.contains(p.name)) continue;
      for (const char* c : {"sigma_xx", "sigma_yy"}) {
        const json& d = pj[p.name]["diff"][c];
        if (d.is_number() && std::abs(d.get<double>()) > worst) worst = std::abs(d.get<double>()), where = n + " " + c;
      }
    }
    if (worst < 0) continue;
    out[p.name] = {{"largest_diff", worst}, {"at", where}, {"fem_scale", scale}, {"scale_from", relaxed ? "A" : p.name},
                   {"ratio", scale > 0 ? json(worst / scale) : json(nullptr)}};
  }
  return out;
}

std::string label_name(std::int64_t l) {
  if (l == kBondCoat) return "BC";
  if (l == kOxide) return "TGO";
  if (l == kTopCoat) return "TC";
  return "layer" + std::to_string(l);
}

json read_json_file(const std::filesystem::path& p, const std::string& what) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw IoError(p.string() + ": cannot open (" + what + ")");
  std::ostringstream s;
  s << in.rdbuf();
  json j = json::parse(s.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(p.string() + ": not a JSON object (" + what + ")");
  return j;
}

/// Stress value in MPa for the tables; "-" for null.
std::string mpa(const json& v) {
  if (!v.is_number()) return "-";
  const double m = v.get<double>() / 1e6;
  char b[32];
  if (std::abs(m) >= 100) std::snprintf(b, sizeof b, "%.0f", m);
  else if (std::abs(m) >= 1) std::snprintf(b, sizeof b, "%.1f", m);
  else std::snprintf(b, sizeof b, "%.3g", m);
  return b;
}
std::string um(const json& at) {
  if (!at.is_object()) return "";
  char b[64];
  std::snprintf(b, sizeof b, "(%.2f, %.2f)", at["x"].get<double>() * 1e6, at["y"].get<double>() * 1e6);
  return b;
}


/// Crack regions of a bond from its ends' labels: "BC", "TGO", "TC" inside a layer, "BC/TGO",
/// "TGO/TC", "BC/TC" across an interface.
std::string bond_region(std::uint8_t a, std::uint8_t b) {
  if (a == b) return label_name(a);
  return label_name(std::min(a, b)) + "/" + label_name(std::max(a, b));
}

/// Per layer r_mu from the results' root attribute r_mu ("BC=0.55,TGO=0.6,TC=0.5"); empty when absent.
std::map<std::uint8_t, double> r_mu_of(const ResultsFile& res) {
  std::map<std::uint8_t, double> out;
  const std::string a = res.attribute("r_mu");
  std::stringstream ss(a);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError(res.path().string() + ": root attribute r_mu = '" + a + "': expected LAYER=VALUE,...");
    const std::string n = item.substr(0, eq);
    const std::uint8_t l = n == "BC" ? kBondCoat : n == "TGO" ? kOxide : n == "TC" ? kTopCoat : 0;
    char* end = nullptr;
    const double v = std::strtod(item.c_str() + eq + 1, &end);
    if (!l || !(v > 0) || *end) throw InputError(res.path().string() + ": root attribute r_mu = '" + a + "': expected LAYER=VALUE with LAYER BC, TGO or TC and VALUE > 0");
    out[l] = v;
  }
  return out;
}

/// An interface's profile at frame k in columns four mean radii wide: per column the highest top
/// (top = true) or the lowest bottom of the discs of `layer`; (x, y) of the columns that have one.
std::vector<std::pair<double, double>> layer_profile(const ResultsFile& res, std::size_t k, std::uint8_t layer, bool top, double* width) {
  const auto& p = res.particles();
  const auto lab = res.layer(k);
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, r_mean = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    x0 = std::min(x0, p.x[i] - p.radius[i]), x1 = std::max(x1, p.x[i] + p.radius[i]), r_mean += p.radius[i] / double(p.size());
  std::vector<std::pair<double, double>> out;
  if (!(x1 > x0) || !(r_mean > 0)) return out;
  const std::size_t bins = std::max<std::size_t>(1, std::size_t((x1 - x0) / (4 * r_mean)));
  const double w = (x1 - x0) / double(bins), inf = std::numeric_limits<double>::infinity();
  std::vector<double> y(bins, top ? -inf : inf);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (lab[i] == layer) {
      const std::size_t b = std::min(bins - 1, std::size_t((p.x[i] - x0) / w));
      y[b] = top ? std::max(y[b], p.y[i] + p.radius[i]) : std::min(y[b], p.y[i] - p.radius[i]);
    }
  for (std::size_t b = 0; b < bins; ++b)
    if (std::isfinite(y[b])) out.emplace_back(x0 + (double(b) + 0.5) * w, y[b]);
  if (width) *width = w;
  return out;
}

/// Length of a profile: the polyline and a half column at each end.
double profile_length(const std::vector<std::pair<double, double>>& pr, double w) {
  if (pr.empty()) return 0;
  double l = w;
  for (std::size_t i = 1; i < pr.size(); ++i) l += std::hypot(pr[i].first - pr[i - 1].first, pr[i].second - pr[i - 1].second);
  return l;
}

/// The profile of an interface at frame k: BC/TGO the TGO's bottom, TGO/TC the TGO's top, BC/TC
/// the BC's top.
std::vector<std::pair<double, double>> interface_profile(const ResultsFile& res, std::size_t k, const std::string& name, double* w) {
  if (name == "BC/TGO") return layer_profile(res, k, kOxide, false, w);
  if (name == "TGO/TC") return layer_profile(res, k, kOxide, true, w);
  return layer_profile(res, k, kBondCoat, true, w);
}

/// Height of a profile at x (linear between columns, constant beyond the ends).
double profile_at(const std::vector<std::pair<double, double>>& pr, double x) {
  if (x <= pr.front().first) return pr.front().second;
  for (std::size_t i = 1; i < pr.size(); ++i)
    if (x <= pr[i].first) {
      const double s = (x - pr[i - 1].first) / (pr[i].first - pr[i - 1].first);
      return pr[i - 1].second + s * (pr[i].second - pr[i - 1].second);
    }
  return pr.back().second;
}

const std::vector<std::string> kCrackRegions = {"BC", "TGO", "TC", "BC/TGO", "TGO/TC", "BC/TC"};

}  // namespace

json report_cracks(const ResultsFile& res, const Packing& pk, std::size_t k) {
  const auto broken = res.read_bond_field(k, "bond_broken");
  const auto damage = res.read_bond_field(k, "bond_damage");
  if (broken.size() != pk.bonds() || damage.size() != pk.bonds())
    throw InputError(res.path().string() + ": frame " + std::to_string(k) + ": bond_broken has " + std::to_string(broken.size()) +
                     " values, bond_damage " + std::to_string(damage.size()) + ", but the packing has " + std::to_string(pk.bonds()) +
                     " bonds: not the packing of this run");
  const auto r_mu = r_mu_of(res);
  const auto lab = res.layer(k);
  std::map<std::string, std::size_t> nb, nd, nall;
  std::map<std::string, double> len;
  for (std::size_t b = 0; b < pk.bonds(); ++b) {
    const auto i = std::size_t(pk.bond_i[b]), j = std::size_t(pk.bond_j[b]);
    if (i >= lab.size() || j >= lab.size())
      throw InputError(res.path().string() + ": the packing's bond " + std::to_string(b) + " joins particle " + std::to_string(std::max(i, j)) +
                       ", but the results hold " + std::to_string(lab.size()) + " particles: not the packing of this run");
    const std::string reg = bond_region(lab[i], lab[j]);
    ++nall[reg];
    if (broken[b] >= 0.5) {
      ++nb[reg];
      const double mu = r_mu.empty() ? 1.0 : 0.5 * (r_mu.count(lab[i]) ? r_mu.at(lab[i]) : 1.0) + 0.5 * (r_mu.count(lab[j]) ? r_mu.at(lab[j]) : 1.0);
      len[reg] += 2 * mu * 0.5 * (pk.radius[i] + pk.radius[j]);
    } else if (damage[b] > 0) {
      ++nd[reg];
    }
  }
  json regions = json::object();
  for (const auto& reg : kCrackRegions) {
    if (!nall.count(reg)) continue;
    json rj = {{"bonds", nall[reg]}, {"broken", nb[reg]}, {"damaged", nd[reg]}, {"crack_length", len[reg]}};
    if (reg.find('/') != std::string::npos) {
      double w = 0;
      const auto profile = interface_profile(res, k, reg, &w);
      const double il = profile_length(profile, w);
      rj["delaminated_fraction"] = double(nb[reg]) / double(nall[reg]);
      rj["interface_length"] = il;
      rj["delaminated_length_fraction"] = il > 0 ? json(len[reg] / il) : json(nullptr);
    }
    regions[reg] = rj;
  }
  std::size_t total = 0;
  for (const auto& [r, n] : nb) total += n;
  return {{"frame", k}, {"time", res.frame_info(k).time}, {"broken", total}, {"regions", regions},
          {"r_mu", r_mu.empty() ? json(nullptr) : json(res.attribute("r_mu"))}};
}

namespace {
}  // namespace

std::pair<std::string, int> cycle_point_name(const std::string& name) {
  if (name.empty() || name[0] < 'A' || name[0] > 'D') return {name, 0};
  if (name.size() == 1) return {name, 1};
  if (name.size() > 7 || name[1] == '0') return {name, 0};
  for (std::size_t i = 1; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return {name, 0};
  return {name.substr(0, 1), std::stoi(name.substr(1))};
}

double oxide_top_length(const ResultsFile& res, std::size_t k) {
  double w = 0;
  const auto top = layer_profile(res, k, kOxide, true, &w);
  return profile_length(top, w);
}

double oxide_mean_thickness(const ResultsFile& res, std::size_t k, double length) {
  const auto& p = res.particles();
  if (p.size() == 0 || !(length > 0)) return 0;
  const auto lab = res.layer(k);
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0, discs = 0, oxide = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    x0 = std::min(x0, p.x[i] - p.radius[i]), x1 = std::max(x1, p.x[i] + p.radius[i]);
    y0 = std::min(y0, p.y[i] - p.radius[i]), y1 = std::max(y1, p.y[i] + p.radius[i]);
    const double a = M_PI * p.radius[i] * p.radius[i];
    discs += a;
    if (lab[i] == kOxide) oxide += a;
  }
  const double phi = discs / ((x1 - x0) * (y1 - y0));
  return oxide / phi / length;
}

double exposure_time(const ResultsFile& res, std::size_t k, double onset) {
  double total = 0;
  for (std::size_t j = 0; j + 1 <= k && j + 1 < res.frames(); ++j) {
    const auto& a = res.frame_info(j);
    const auto& b = res.frame_info(j + 1);
    if (!a.temperature || !b.temperature) return 0;
    const double Ta = *a.temperature, Tb = *b.temperature, dt = b.time - a.time;
    if (Ta >= onset && Tb >= onset) total += dt;
    else if (Ta >= onset || Tb >= onset) {
      const double s = (onset - Ta) / (Tb - Ta);  // crossing, as a fraction of the interval
      total += Ta >= onset ? s * dt : (1 - s) * dt;
    }
  }
  return total;
}

json paper_reported_values() {
  return {{"source", "paper-dem-tbc-creep, section 3, for its SEM-derived cell (docs/conventions.md, reference case 3)"},
          {"A_sigma_xx_min", {{"value", -181e6}, {"where", "BC/TGO interface at the peak (compression)"}}},
          {"A_sigma_xx_max", {{"value", 234e6}, {"where", "BC/TGO interface at the valley (tension)"}}},
          {"D_BC_sigma_xx_max", {{"value", 681e6}, {"where", "BC at the peaks (tension)"}}},
          {"A_TC_max", {{"value", 2.11e6}, {"where", "TC"}}},
          {"B_TC_max", {{"value", 0.29e6}, {"where", "TC"}}},
          {"C_interface", {{"value", 0.02e6}, {"where", "interface stresses after the 10 h dwell (creep relaxation)"}}},
          {"dem_vs_fem_heating", "within 4.2 % during heating"}};
}

json report_json(const ResultsFile& res, const ReportOptions& o) {
  if (res.frames() == 0) throw IoError(res.path().string() + ": the file holds no frames");
  json notes = json::array();
  const double t0 = res.frame_info(0).time, t1 = res.frame_info(res.frames() - 1).time;
  // Cycle points -> frames.
  std::vector<std::size_t> frame_of;
  json points = json::object();
  for (const auto& p : o.points) {
    const double tol = 1e-6 * std::max(1.0, std::abs(p.time));
    if (p.time < t0 - tol || p.time > t1 + tol)
      throw InputError("cycle point " + p.name + " = " + format_number(p.time) + " s: outside the run's frames (t = " + format_number(t0) + " .. " +
                       format_number(t1) + " s)");
    const std::size_t k = res.nearest_frame(p.time);
    const double ft = res.frame_info(k).time;
    if (std::abs(ft - p.time) > tol)
      notes.push_back(p.name + ": no frame at t = " + format_number(p.time) + " s; the nearest frame " + std::to_string(k) + " (t = " + format_number(ft) +
                      " s) is reported");
    frame_of.push_back(k);
    json pj = {{"time", p.time}, {"frame", k}, {"frame_time", ft}};
    pj["temperature"] = res.frame_info(k).temperature ? json(*res.frame_info(k).temperature) : json(nullptr);
    points[p.name] = pj;
  }
  // Probes.
  std::vector<std::string> names = o.probes;
  if (names.empty()) {
    const auto have = res.probe_names();
    for (int i = 1; i <= 6; ++i)
      if (std::find(have.begin(), have.end(), "P" + std::to_string(i)) != have.end()) names.push_back("P" + std::to_string(i));
    if (names.empty()) names = have;
  }
  json probes = json::object();
  std::map<std::string, ProbeSeries> series;
  for (const auto& n : names) {
    ProbeSeries ps = res.read_probe(n);
    const bool averaged = ps.series.count("count") > 0;
    json pj = {{"x", ps.x}, {"y", ps.y}, {"particle", ps.particle}, {"averaged", averaged}};
    pj["radius"] = averaged ? json(ps.radius) : json(nullptr);
    pj["layer"] = ps.layer ? json(label_name(ps.layer)) : json(nullptr);
    pj["fit"] = ps.fit.empty() ? json(nullptr) : json(ps.fit);
    pj["fit_radius"] = ps.fit_radius > 0 ? json(ps.fit_radius) : json(nullptr);
    if (!averaged) notes.push_back(n + ": the results file holds the nearest particle's series only (no count): count 1, scatter null");
    for (std::size_t i = 0; i < o.points.size(); ++i) {
      const std::size_t k = frame_of[i];
      const double count = averaged ? ps.series.at("count")[k] : 1.0;
      json v = {{"frame_time", ps.series.at("time")[k]}, {"count", std::int64_t(std::llround(count))}};
      // a recovered value needs particles in its fit, a disc mean in its disc
      const bool recovered = ps.series.count("fit_count") > 0;
      const double support = recovered ? ps.series.at("fit_count")[k] : count;
      json sc = json::object();
      for (const auto& [key, s] : kComponents) {
        const bool ok = support > 0 && ps.series.count(s);
        v[key] = ok ? json(ps.series.at(s)[k]) : json(nullptr);
        sc[key] = ok && ps.series.count("scatter_" + s) ? json(ps.series.at("scatter_" + s)[k]) : json(nullptr);
      }
      if (ps.series.count("szz")) {  // plane strain
        v["sigma_zz"] = support > 0 ? json(ps.series.at("szz")[k]) : json(nullptr);
        sc["sigma_zz"] = count > 0 && ps.series.count("scatter_szz") ? json(ps.series.at("scatter_szz")[k]) : json(nullptr);
      }
      v["scatter"] = sc;
      // The probe's values are recovered at its point (se_<c>: their standard errors); files
      // that have them keep the disc mean beside (mean_<c>).
      if (ps.series.count("se_sxx") && ps.series.count("fit_count")) {
        json mean = json::object(), se = json::object();
        for (const auto& [key, s] : std::vector<std::pair<std::string, std::string>>{
                 {"sigma_xx", "sxx"}, {"sigma_yy", "syy"}, {"sigma_xy", "sxy"}, {"sigma_zz", "szz"}}) {
          if (!ps.series.count("se_" + s)) continue;
          se[key] = support > 0 ? json(ps.series.at("se_" + s)[k]) : json(nullptr);
          mean[key] = count > 0 ? json(ps.series.at("mean_" + s)[k]) : json(nullptr);
        }
        if (count > 0) {  // von Mises of the mean stress, as the disc-mean files had it
          const double a = mean["sigma_xx"], b = mean["sigma_yy"], t = mean["sigma_xy"];
          const double z = mean.contains("sigma_zz") ? mean["sigma_zz"].get<double>() : 0.0;
          mean["von_mises"] = std::sqrt(std::max(0.0, 0.5 * ((a - b) * (a - b) + (b - z) * (b - z) + (z - a) * (z - a)) + 3 * t * t));
        } else {
          mean["von_mises"] = nullptr;
        }
        v["standard_error"] = se;
        v["disc_mean"] = mean;
        v["fit_count"] = std::int64_t(std::llround(ps.series.at("fit_count")[k]));
      }
      if (recovered && count == 0 && support > 0) {
        // the value comes from the fit alone: no particle centre within the probe's radius
        const std::string why = n + " at " + o.points[i].name + ": no disc (no particle centre within " + format_number(ps.radius * 1e6, 3) +
                                " um of the point); the value is recovered from the " + std::to_string(std::llround(support)) +
                                " particles within the fit radius, disc_mean null";
        v["note"] = why;
        notes.push_back(why);
      }
      if (support == 0) {
        const std::string why = n + " at " + o.points[i].name + ": no " + (ps.layer ? label_name(ps.layer) : std::string("layer")) +
                                " particle within " + format_number((recovered && ps.fit_radius > 0 ? ps.fit_radius : ps.radius) * 1e6, 3) +
                                " um of the point in this frame's labels" +
                                (ps.layer == kTopCoat ? " (TGO growth may have turned them into oxide)" : "") + ": values null";
        v["note"] = why;
        notes.push_back(why);
      }
      pj[o.points[i].name] = v;
    }
    probes[n] = pj;
    series.emplace(n, std::move(ps));
  }
  // Layer extremes of sigma_xx (the frame's labels).
  const auto& part = res.particles();
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, r_mean = 0;
  for (std::size_t p = 0; p < part.size(); ++p)
    x_lo = std::min(x_lo, part.x[p] - part.radius[p]), x_hi = std::max(x_hi, part.x[p] + part.radius[p]),
    y_lo = std::min(y_lo, part.y[p] - part.radius[p]), r_mean += part.radius[p] / double(part.size());
  const double margin = o.edge_margin >= 0 ? o.edge_margin : 6 * r_mean;
  std::vector<char> interior(part.size());
  for (std::size_t p = 0; p < part.size(); ++p)
    interior[p] = part.x[p] - x_lo > margin && x_hi - part.x[p] > margin && part.y[p] - y_lo > margin;
  json layers = json::object();
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const std::size_t k = frame_of[i];
    const auto sxx = res.read_field(k, "sxx");
    const auto lab = res.layer(k);
    for (std::uint8_t l : {kBondCoat, kOxide, kTopCoat}) {
      // Extremes over the layer's particles (all, or the interior ones only).
      auto extremes = [&](bool inner) {
        std::size_t n = 0, imin = 0, imax = 0;
        double sum = 0;
        for (std::size_t p = 0; p < lab.size(); ++p) {
          if (lab[p] != l || (inner && !interior[p])) continue;
          if (n == 0 || sxx[p] < sxx[imin]) imin = p;
          if (n == 0 || sxx[p] > sxx[imax]) imax = p;
          sum += sxx[p];
          ++n;
        }
        json lj = {{"count", n}};
        if (n) {
          lj["sigma_xx_min"] = sxx[imin];
          lj["sigma_xx_min_at"] = {{"x", part.x[imin]}, {"y", part.y[imin]}, {"particle", imin}};
          lj["sigma_xx_max"] = sxx[imax];
          lj["sigma_xx_max_at"] = {{"x", part.x[imax]}, {"y", part.y[imax]}, {"particle", imax}};
          lj["sigma_xx_mean"] = sum / double(n);
        } else {
          for (const char* key : {"sigma_xx_min", "sigma_xx_min_at", "sigma_xx_max", "sigma_xx_max_at", "sigma_xx_mean"}) lj[key] = nullptr;
        }
        return lj;
      };
      json lj = extremes(false);
      lj["frame"] = k;
      lj["time"] = res.frame_info(k).time;
      lj["interior"] = extremes(true);
      lj["interior"]["edge_margin"] = margin;
      layers[label_name(l)][o.points[i].name] = lj;
    }
  }
  // Stage times.
  json stages = json::object();
  double total = 0;
  for (const auto& [name, file] : o.stages) {
    const json s = read_json_file(file, "summary of stage " + name);
    if (!s.contains("seconds") || !s["seconds"].is_number())
      throw InputError(file.string() + ": stage " + name + ": no number 'seconds'");
    json sj = {{"seconds", s["seconds"]}, {"summary", file.string()}};
    for (const char* key : {"particles", "bonds", "frames", "steps", "creep_steps", "rejected_steps", "factorisations", "solves",
                            "refinement_iterations", "peak_rss_mb", "solver", "wall_seconds"})
      if (s.contains(key) && (s[key].is_number() || s[key].is_string())) sj[key] = s[key];
    if (s.contains("timings") && s["timings"].is_object()) sj["timings"] = s["timings"];  // simulate's phases
    total += s["seconds"].get<double>();
    stages[name] = sj;
  }
  stages["total_seconds"] = total;
  // The paper's values beside ours.
  auto layer_at = [&](const std::string& l, const std::string& p) -> const json* {
    if (!layers.contains(l) || !layers[l].contains(p)) return nullptr;
    return &layers[l][p];
  };
  auto has_point = [&](const std::string& p) { return points.contains(p); };
  json comparison = json::array();
  // Several cycles: the paper's single-cycle values beside the first cycle's (A1, B1, ...).
  auto alias = [&](const std::string& p) { return has_point(p) || !has_point(p + "1") ? p : p + "1"; };
  const std::string pA = alias("A"), pC = alias("C"), pD = alias("D");
  const json paper = paper_reported_values();
  if (has_point(pA)) {
    // BC and TGO together (the interface region of the paper's statement).
    for (const char* which : {"min", "max"}) {
      json best = nullptr, at = nullptr;
      std::string in;
      for (const char* l : {"BC", "TGO"}) {
        const json* lj = layer_at(l, pA);
        if (!lj || (*lj)[std::string("sigma_xx_") + which].is_null()) continue;
        const double v = (*lj)[std::string("sigma_xx_") + which];
        if (best.is_null() || (std::string(which) == "min" ? v < best.get<double>() : v > best.get<double>()))
          best = v, at = (*lj)[std::string("sigma_xx_") + which + "_at"], in = l;
      }
      const std::string key = std::string("A_sigma_xx_") + which;
      json ib = nullptr, iat = nullptr;
      for (const char* l : {"BC", "TGO"}) {
        const json* lj = layer_at(l, pA);
        if (!lj || (*lj)["interior"][std::string("sigma_xx_") + which].is_null()) continue;
        const double v = (*lj)["interior"][std::string("sigma_xx_") + which];
        if (ib.is_null() || (std::string(which) == "min" ? v < ib.get<double>() : v > ib.get<double>()))
          ib = v, iat = (*lj)["interior"][std::string("sigma_xx_") + which + "_at"];
      }
      comparison.push_back({{"quantity", std::string("sigma_xx ") + which + " in BC and TGO at A"}, {"paper", paper[key]["value"]},
                            {"paper_where", paper[key]["where"]}, {"ours", best}, {"ours_at", at}, {"ours_layer", in},
                            {"ours_interior", ib}, {"ours_interior_at", iat}});
    }
  }
  if (has_point(pD))
    if (const json* lj = layer_at("BC", pD))
      comparison.push_back({{"quantity", "sigma_xx max in the BC at D"}, {"paper", paper["D_BC_sigma_xx_max"]["value"]},
                            {"paper_where", paper["D_BC_sigma_xx_max"]["where"]}, {"ours", (*lj)["sigma_xx_max"]},
                            {"ours_at", (*lj)["sigma_xx_max_at"]}, {"ours_layer", "BC"},
                            {"ours_interior", (*lj)["interior"]["sigma_xx_max"]}, {"ours_interior_at", (*lj)["interior"]["sigma_xx_max_at"]}});
  for (const char* p : {"A", "B"})
    if (has_point(alias(p)))
      if (const json* lj = layer_at("TC", alias(p))) {
        const std::string key = std::string(p) + "_TC_max";
        comparison.push_back({{"quantity", std::string("sigma_xx max in the TC at ") + p}, {"paper", paper[key]["value"]},
                              {"paper_where", paper[key]["where"]}, {"ours", (*lj)["sigma_xx_max"]},
                              {"ours_at", (*lj)["sigma_xx_max_at"]}, {"ours_layer", "TC"},
                              {"ours_interior", (*lj)["interior"]["sigma_xx_max"]},
                              {"ours_interior_at", (*lj)["interior"]["sigma_xx_max_at"]}});
      }
  if (has_point(pC)) {
    json best = nullptr;
    std::string who;
    for (const auto& n : names) {
      const json& v = probes[n][pC];
      for (const char* c : {"sigma_xx", "sigma_yy", "sigma_xy"})
        if (v[c].is_number() && (best.is_null() || std::abs(v[c].get<double>()) > best.get<double>()))
          best = std::abs(v[c].get<double>()), who = n + " " + c;
    }
    comparison.push_back({{"quantity", "largest |stress component| at the probes at C"}, {"paper", paper["C_interface"]["value"]},
                          {"paper_where", paper["C_interface"]["where"]}, {"ours", best}, {"ours_at", nullptr}, {"ours_layer", who},
                          {"ours_interior", nullptr}, {"ours_interior_at", nullptr}});
  }
  // Per cycle: the probes at the cycle's A..D and the oxide at its end (its last point's frame).
  json cycles = json::array();
  {
    std::map<int, std::vector<std::size_t>> of_cycle;  // cycle -> indices into o.points
    for (std::size_t i = 0; i < o.points.size(); ++i)
      if (const auto [letter, c] = cycle_point_name(o.points[i].name); c > 0) of_cycle[c].push_back(i);
    const double length = of_cycle.empty() ? 0.0 : oxide_top_length(res, 0);
    const double h0 = of_cycle.empty() ? 0.0 : oxide_mean_thickness(res, 0, length);
    for (const auto& [c, idx] : of_cycle) {
      json cj = {{"cycle", c}};
      json pts = json::object(), pr = json::object();
      std::size_t last = idx.front();
      for (std::size_t i : idx) {
        const std::string letter = cycle_point_name(o.points[i].name).first;
        pts[letter] = {{"name", o.points[i].name}, {"time", o.points[i].time}, {"frame", frame_of[i]}};
        if (o.points[i].time > o.points[last].time) last = i;
        for (const auto& n : names) {
          json v = json::object();
          for (const auto& [key, sname] : kComponents) v[key] = probes[n][o.points[i].name][key];
          pr[n][letter] = v;
        }
      }
      const std::size_t k = frame_of[last];
      const double h = oxide_mean_thickness(res, k, length), te = exposure_time(res, k, o.oxidation_onset);
      cj["points"] = pts;
      cj["probes"] = pr;
      cj["oxide"] = {{"at", o.points[last].name}, {"frame", k}, {"time", res.frame_info(k).time},
                     {"mean_thickness", h}, {"grown", h - h0}, {"exposure_time", te},
                     {"theory_grown", o.growth_constant * std::sqrt(te)}};
      cj["oxide"]["interface_length"] = length;
      cycles.push_back(cj);
    }
  }
  // Cracks (bond_failure): per cycle point, per cycle (its last point) and the first crack.
  json cracks = nullptr;
  const bool has_damage = [&] {
    const auto f = res.bond_fields(res.frames() - 1);
    return std::find(f.begin(), f.end(), "bond_broken") != f.end() && std::find(f.begin(), f.end(), "bond_damage") != f.end();
  }();
  if (has_damage && !o.packing) {
    notes.push_back("the results hold bond damage (bond_failure), but no packing was given (--packing): no crack section");
  } else if (has_damage) {
    cracks = json::object();
    json at_points = json::object();
    for (std::size_t i = 0; i < o.points.size(); ++i) at_points[o.points[i].name] = report_cracks(res, *o.packing, frame_of[i]);
    cracks["points"] = at_points;
    for (auto& cj : cycles) cj["cracks"] = report_cracks(res, *o.packing, cj["oxide"]["frame"].get<std::size_t>());
    // The first frame with a broken bond; its bonds, the first of them (lowest index) located.
    json first = nullptr;
    for (std::size_t k = 0; k < res.frames() && first.is_null(); ++k) {
      const auto f = res.bond_fields(k);
      if (std::find(f.begin(), f.end(), "bond_broken") == f.end()) continue;
      const auto br = res.read_bond_field(k, "bond_broken");
      if (br.size() != o.packing->bonds())
        throw InputError(res.path().string() + ": frame " + std::to_string(k) + ": bond_broken has " + std::to_string(br.size()) +
                         " values, but the packing has " + std::to_string(o.packing->bonds()) + " bonds: not the packing of this run");
      std::size_t n = 0, b0 = 0;
      for (std::size_t b = br.size(); b-- > 0;)
        if (br[b] >= 0.5) ++n, b0 = b;
      if (!n) continue;
      const auto lab = res.layer(k);
      const auto i = std::size_t(o.packing->bond_i[b0]), j = std::size_t(o.packing->bond_j[b0]);
      const double x = 0.5 * (part.x[i] + part.x[j]), y = 0.5 * (part.y[i] + part.y[j]), t = res.frame_info(k).time;
      const std::string reg = bond_region(lab[i], lab[j]);
      first = {{"frame", k}, {"time", t}, {"bond", b0}, {"x", x}, {"y", y}, {"region", reg}, {"broken_in_frame", n}};
      // The cycle: the first whose last point is at or after t.
      json cyc = nullptr;
      for (const auto& cj : cycles)
        if (cj["oxide"]["time"].get<double>() >= t - 1e-6 * std::max(1.0, std::abs(t))) {
          cyc = cj["cycle"];
          break;
        }
      first["cycle"] = cyc;
      // Peak or valley of the rough interface (BC/TGO, frame 0) below or at the crack.
      double w = 0;
      auto pr = interface_profile(res, 0, "BC/TGO", &w);
      if (pr.size() < 3) pr = interface_profile(res, 0, "BC/TC", &w);
      json where = nullptr;
      if (pr.size() >= 3) {
        double lo = pr.front().second, hi = lo;
        for (const auto& q : pr) lo = std::min(lo, q.second), hi = std::max(hi, q.second);
        if (hi - lo > 2 * r_mean) {
          const double s = (profile_at(pr, x) - lo) / (hi - lo);
          where = s >= 2.0 / 3.0 ? "peak" : s <= 1.0 / 3.0 ? "valley" : "flank";
        }
      }
      first["interface_feature"] = where;
      first["place"] = where.is_null() ? reg
                                       : reg + (reg.find('/') != std::string::npos ? " at a " : " above a ") + where.get<std::string>() +
                                             " of the BC/TGO interface";
    }
    cracks["first_crack"] = first;
    if (first.is_null()) notes.push_back("bond_failure: no bond broke in the run");
    cracks["method"] =
        "per region (layers BC, TGO, TC inside; interfaces BC/TGO, TGO/TC, BC/TC across, from the frame's labels of a bond's "
        "two ends): broken = bonds with bond_broken = 1, damaged = 0 < bond_damage < 1; crack_length = sum over the broken "
        "bonds of the width h = 2 r_mu r_mean of the bond's beam section (the length of crack a broken bond stands for; r_mu "
        "per layer from the results' r_mu, 1 where absent); delaminated_fraction = broken / all crossing bonds, "
        "delaminated_length_fraction = crack_length / interface_length (the interface's polyline in columns four mean radii "
        "wide, the frame's labels); first crack: the first frame with a broken bond, its lowest-index broken bond's midpoint "
        "(reference positions), interface_feature = peak / valley / flank from the height of the frame-0 BC/TGO interface "
        "there (upper, lower, middle third of its range; null when the range is under 2 mean radii); per cycle at its last point";
  }
  json out = {{"format", "tbc-report"}, {"version", 1}, {"title", o.title}, {"source", res.path().string()},
              {"post_version", version()}, {"units", "Pa, m, s, degC"}, {"run", o.run}, {"points", points},
              {"probes", probes}, {"layers", layers}, {"stages", stages}, {"paper", paper}, {"comparison", comparison},
              {"method", "probes: the stress recovered at the point by a least-squares fit over the particles of the probe's "
                         "layer within fit_radius (standard_error: its correlated standard error; disc_mean: the mean over the "
                         "particles within radius, scatter: their standard deviation; von_mises of the recovered stress) at the "
                         "frame of the cycle point; layers: extremes of the particles' sigma_xx in the frame's labels"}};
  out["solver"] = res.attribute("solver");
  out["cycles"] = cycles;
  if (!cracks.is_null()) out["cracks"] = cracks;
  out["cycles_method"] =
      "per cycle k: the probes at A_k..D_k (as under probes); oxide at the cycle's last point: mean_thickness = the TGO "
      "discs' area / the packing's area fraction / interface_length (the length of the initial TGO's top, a polyline "
      "through the highest TGO disc top in columns four mean radii wide; the frame's labels), grown = that minus frame 0's, "
      "exposure_time = time at T >= " + format_number(o.oxidation_onset) + " degC from the frames' temperatures, theory_grown = K "
      "sqrt(exposure_time) with K = " + format_number(o.growth_constant) + " m s^-0.5 (tgo_growth's default)";
  // The finite-element reference beside ours.
  if (o.fem_probes) {
    const json fem = read_json_file(*o.fem_probes, "FEM probe JSON of post fem-probes");
    if (fem.value("format", "") != "tbc-fem-probes") throw InputError(o.fem_probes->string() + ": not a post fem-probes file (format)");
    json fj = {{"source", o.fem_probes->string()}};
    std::set<std::string> time_noted;
    const json model = fem.value("model", json::object());
    for (const char* key : {"element_size", "element", "plane", "creep", "tgo_growth"})
      fj[key] = model.is_object() && model.contains(key) ? model[key] : json(nullptr);
    json fp = json::object();
    for (const auto& n : names) {
      if (!fem.contains("probes") || !fem["probes"].contains(n)) {
        notes.push_back("FEM: no probe " + n + " in " + o.fem_probes->string());
        continue;
      }
      json pj = json::object();
      for (const auto& p : o.points) {
        if (!fem["probes"][n].contains(p.name)) continue;
        const json& f = fem["probes"][n][p.name];
        const json& ours = probes[n][p.name];
        if (f.contains("time") && f["time"].is_number() && std::abs(f["time"].get<double>() - p.time) > 1e-6 * std::max(1.0, std::abs(p.time)) &&
            time_noted.insert(p.name).second)
          notes.push_back("FEM: point " + p.name + " is at t = " + format_number(f["time"].get<double>()) + " s in the FEM and at " + format_number(p.time) +
                          " s here (another temperature history: the difference compares different states)");
        json fv = json::object(), dv = json::object();
        for (const auto& [key, s] : kComponents) {
          fv[key] = f.contains(key) ? f[key] : json(nullptr);
          dv[key] = fv[key].is_number() && ours[key].is_number() ? json(ours[key].get<double>() - fv[key].get<double>()) : json(nullptr);
        }
        if (f.contains("sigma_zz")) {
          fv["sigma_zz"] = f["sigma_zz"];
          if (ours.contains("sigma_zz") && ours["sigma_zz"].is_number() && f["sigma_zz"].is_number())
            dv["sigma_zz"] = ours["sigma_zz"].get<double>() - f["sigma_zz"].get<double>();
        }
        pj[p.name] = {{"fem", fv}, {"diff", dv}};
      }
      fp[n] = pj;
    }
    fj["probes"] = fp;
    fj["diff"] = "ours - FEM";
    fj["worst"] = fem_worst(fp, o.points);
    const json eff = o.run.is_object() ? o.run.value("effects", json(nullptr)) : json(nullptr);
    const bool grows = eff.is_array() && std::find(eff.begin(), eff.end(), "tgo_growth") != eff.end();
    if (grows && !(fj["tgo_growth"].is_boolean() && fj["tgo_growth"].get<bool>()))
      notes.push_back("FEM: the finite-element reference is the no-growth variant; this run grows the TGO (B, C, D differ by design; "
                      "compare EFFECTS without tgo_growth)");
    out["fem"] = fj;
  }
  out["notes"] = notes;
  return out;
}

std::string report_markdown(const json& r) {
  std::ostringstream md;
  md << "# " << r.value("title", "report") << "\n\n";
  md << "Results: `" << r.value("source", "") << "`; post " << r.value("post_version", "") << ". Stresses in MPa.\n\n";
  if (r.contains("run") && r["run"].is_object() && !r["run"].empty()) {
    md << "## Run\n\n| key | value |\n|---|---|\n";
    for (const auto& [k, v] : r["run"].items()) md << "| " << k << " | " << (v.is_string() ? v.get<std::string>() : v.dump()) << " |\n";
    md << "\n";
  }
  md << "## Stage times\n\n| stage | seconds |\n|---|---|\n";
  for (const auto& [k, v] : r["stages"].items()) {
    if (k == "total_seconds") continue;
    md << "| " << k << " | " << format_number(v["seconds"].get<double>(), 4) << " |\n";
  }
  md << "| total | " << format_number(r["stages"]["total_seconds"].get<double>(), 4) << " |\n\n";
  for (const auto& [k, v] : r["stages"].items()) {  // a stage's phases (simulate's timings)
    if (!v.is_object() || !v.contains("timings") || !v["timings"].is_object()) continue;
    md << "Phases of " << k << ":\n\n| phase | seconds | count |\n|---|---|---|\n";
    for (const auto& [p, t] : v["timings"].items())
      if (t.is_object() && t.contains("seconds") && t["seconds"].is_number())
        md << "| " << p << " | " << format_number(t["seconds"].get<double>(), 3) << " | "
           << (t.contains("count") && t["count"].is_number() ? t["count"].dump() : std::string("-")) << " |\n";
    md << "\n";
  }
  // Cycle points.
  std::vector<std::string> pts;
  for (const auto& [k, v] : r["points"].items()) pts.push_back(k);
  std::sort(pts.begin(), pts.end(), [&](const std::string& a, const std::string& b) {
    return r["points"][a]["time"].get<double>() < r["points"][b]["time"].get<double>();
  });
  md << "## Cycle points\n\n| point | time [s] | frame | frame time [s] | T [degC] |\n|---|---|---|---|---|\n";
  for (const auto& p : pts) {
    const json& v = r["points"][p];
    md << "| " << p << " | " << format_number(v["time"].get<double>()) << " | " << v["frame"] << " | " << format_number(v["frame_time"].get<double>())
       << " | " << (v["temperature"].is_number() ? format_number(v["temperature"].get<double>(), 5) : "-") << " |\n";
  }
  md << "\n## Probes (sigma_xx / sigma_yy / sigma_xy / von Mises, MPa)\n\n"
        "Values recovered at the point (a least-squares fit over the particles of the probe's layer, docs/accuracy.md) with "
        "the standard errors of sigma_xx / sigma_yy and the particles fitted; older files: the disc mean, its count and the "
        "scatter of sigma_xx.\n\n";
  md << "| probe | layer | (x, y) um |";
  for (const auto& p : pts) md << " " << p << " |";
  md << "\n|---|---|---|";
  for (std::size_t i = 0; i < pts.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [n, pj] : r["probes"].items()) {
    md << "| " << n << " | " << (pj["layer"].is_string() ? pj["layer"].get<std::string>() : "-") << " | " << um(pj) << " |";
    for (const auto& p : pts) {
      const json& v = pj[p];
      if (v["sigma_xx"].is_null()) {
        md << " null (no disc, n = 0) |";
        continue;
      }
      md << " " << mpa(v["sigma_xx"]) << " / " << mpa(v["sigma_yy"]) << " / " << mpa(v["sigma_xy"]) << " / " << mpa(v["von_mises"])
         << (v.contains("sigma_zz") ? " (szz " + mpa(v["sigma_zz"]) + ")" : std::string());
      if (v.contains("standard_error"))
        md << " (+-" << mpa(v["standard_error"]["sigma_xx"]) << " / " << mpa(v["standard_error"]["sigma_yy"]) << ", fit n = " << v["fit_count"]
           << (v["count"] == 0 ? ", no disc" : "") << ") |";
      else
        md << " (n = " << v["count"] << ", +-" << mpa(v["scatter"]["sigma_xx"]) << ") |";
    }
    md << "\n";
  }
  if (r.contains("cycles") && r["cycles"].is_array() && !r["cycles"].empty()) {
    md << "\n## Per cycle (sigma_xx / sigma_yy at A / B / C / D of the cycle, MPa; oxide at the cycle's end)\n\n"
       << "Oxide: the TGO's mean thickness from the frame's labels, its growth since t = 0, the exposure time at T >= the "
          "onset and K sqrt(t_exp) (docs/thermal_cycles.md).\n\n| cycle | probe | A | B | C | D |\n|---|---|---|---|---|---|\n";
    for (const auto& c : r["cycles"]) {
      for (const auto& [n, pv] : c["probes"].items()) {
        md << "| " << c["cycle"] << " | " << n << " |";
        for (const char* l : {"A", "B", "C", "D"}) {
          if (!pv.contains(l)) {
            md << " - |";
            continue;
          }
          md << " " << mpa(pv[l]["sigma_xx"]) << " / " << mpa(pv[l]["sigma_yy"]) << " |";
        }
        md << "\n";
      }
    }
    md << "\n| cycle | at | time [s] | TGO mean thickness [um] | grown [um] | exposure [h] | K sqrt(t_exp) [um] | interface length [um] |\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (const auto& c : r["cycles"]) {
      const json& ox = c["oxide"];
      md << "| " << c["cycle"] << " | " << ox["at"].get<std::string>() << " | " << format_number(ox["time"].get<double>()) << " | "
         << format_number(ox["mean_thickness"].get<double>() * 1e6, 4) << " | " << format_number(ox["grown"].get<double>() * 1e6, 4) << " | "
         << format_number(ox["exposure_time"].get<double>() / 3600, 5) << " | " << format_number(ox["theory_grown"].get<double>() * 1e6, 4) << " | "
         << format_number(ox["interface_length"].get<double>() * 1e6, 4) << " |\n";
    }
  }
  if (r.contains("cracks") && r["cracks"].is_object()) {
    const json& c = r["cracks"];
    md << "\n## Cracks (bond_failure)\n\n";
    const json& f = c["first_crack"];
    if (f.is_null()) md << "No bond broke in the run.\n\n";
    else
      md << "First crack: frame " << f["frame"] << ", t = " << format_number(f["time"].get<double>()) << " s, cycle "
         << (f["cycle"].is_null() ? std::string("-") : f["cycle"].dump()) << ", at " << um(f) << " um, " << f["place"].get<std::string>()
         << " (" << f["broken_in_frame"] << " bonds broken in that frame).\n\n";
    md << "Crack length: the sum over the broken bonds of their beam section's width h = 2 r_mu r_mean (the crack a bond stands "
          "for); delaminated: broken / all crossing bonds, and crack length / interface length.\n\n"
          "| point | region | broken | damaged | bonds | crack length [um] | delaminated (bonds) | delaminated (length) |\n"
          "|---|---|---|---|---|---|---|---|\n";
    auto rows = [&](const std::string& label, const json& cj) {
      for (const auto& [reg, v] : cj["regions"].items()) {
        md << "| " << label << " | " << reg << " | " << v["broken"] << " | " << v["damaged"] << " | " << v["bonds"] << " | "
           << format_number(v["crack_length"].get<double>() * 1e6, 4) << " | ";
        if (v.contains("delaminated_fraction")) {
          md << format_number(100 * v["delaminated_fraction"].get<double>(), 3) << " % | "
             << (v["delaminated_length_fraction"].is_number() ? format_number(100 * v["delaminated_length_fraction"].get<double>(), 3) + " %"
                                                              : std::string("-"))
             << " |\n";
        } else {
          md << "- | - |\n";
        }
      }
    };
    for (const auto& p : pts)
      if (c["points"].contains(p)) rows(p, c["points"][p]);
    if (r.contains("cycles") && r["cycles"].is_array() && !r["cycles"].empty() && r["cycles"][0].contains("cracks")) {
      md << "\nPer cycle (at its last point):\n\n| cycle | region | broken | damaged | bonds | crack length [um] | delaminated (bonds) | "
            "delaminated (length) |\n|---|---|---|---|---|---|---|---|\n";
      for (const auto& cy : r["cycles"]) rows(std::to_string(cy["cycle"].get<int>()), cy["cracks"]);
    }
  }
  double margin = 0;
  for (const auto& [l, lv] : r["layers"].items())
    for (const auto& [p, v] : lv.items()) margin = v["interior"].value("edge_margin", 0.0);
  md << "\n## sigma_xx extremes per layer (MPa, at (x, y) um; the frame's layer labels)\n\n"
     << "All particles, and the interior: farther than " << format_number(margin * 1e6, 3)
     << " um from the left, right and bottom edges (the constrained edges).\n\n";
  md << "| layer | point | n | min | at | max | at | mean | interior min | at | interior max | at |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const char* l : {"BC", "TGO", "TC"}) {
    if (!r["layers"].contains(l)) continue;
    for (const auto& p : pts) {
      const json& v = r["layers"][l][p];
      const json& in = v["interior"];
      md << "| " << l << " | " << p << " | " << v["count"] << " | " << mpa(v["sigma_xx_min"]) << " | " << um(v["sigma_xx_min_at"])
         << " | " << mpa(v["sigma_xx_max"]) << " | " << um(v["sigma_xx_max_at"]) << " | " << mpa(v["sigma_xx_mean"]) << " | "
         << mpa(in["sigma_xx_min"]) << " | " << um(in["sigma_xx_min_at"]) << " | " << mpa(in["sigma_xx_max"]) << " | "
         << um(in["sigma_xx_max_at"]) << " |\n";
    }
  }
  md << "\n## Beside the paper (its SEM-derived cell; docs/conventions.md)\n\n"
        "| quantity | paper | ours | ours at (x, y) um | ours, interior | at (x, y) um |\n|---|---|---|---|---|---|\n";
  for (const auto& c : r["comparison"]) {
    md << "| " << c["quantity"].get<std::string>() << " | " << mpa(c["paper"]) << " (" << c["paper_where"].get<std::string>() << ") | "
       << mpa(c["ours"]) << " | " << um(c["ours_at"]) << (c["ours_layer"].get<std::string>().empty() ? "" : " " + c["ours_layer"].get<std::string>())
       << " | " << mpa(c.value("ours_interior", json(nullptr))) << " | " << um(c.value("ours_interior_at", json(nullptr))) << " |\n";
  }
  md << "\nThe paper also reports DEM against FEM within 4.2 % during heating.\n";
  if (r.contains("fem")) {
    const json& f = r["fem"];
    md << "\n## Beside the finite-element reference\n\n`" << f["source"].get<std::string>() << "`: element size "
       << (f["element_size"].is_number() ? format_number(f["element_size"].get<double>() * 1e6, 3) + " um" : std::string("?")) << ", "
       << (f["element"].is_string() ? f["element"].get<std::string>() : std::string("?")) << ", plane "
       << (f["plane"].is_string() ? f["plane"].get<std::string>() : std::string("?")) << ", creep " << f["creep"].dump()
       << ", no TGO growth. Diff = ours - FEM (MPa).\n\n";
    md << "| probe | point | ours sxx | FEM sxx | diff | ours syy | FEM syy | diff | ours vM | FEM vM | diff |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [n, pj] : f["probes"].items())
      for (const auto& p : pts) {
        if (!pj.contains(p)) continue;
        const json& ours = r["probes"][n][p];
        const json& fv = pj[p]["fem"];
        const json& dv = pj[p]["diff"];
        md << "| " << n << " | " << p;
        for (const char* c : {"sigma_xx", "sigma_yy", "von_mises"}) md << " | " << mpa(ours[c]) << " | " << mpa(fv[c]) << " | " << mpa(dv[c]);
        md << " |\n";
      }
    if (f.contains("worst") && !f["worst"].empty()) {
      md << "\nLargest |diff| of sigma_xx and sigma_yy over the probes, against the FEM's largest |sigma_xx|, |sigma_yy| over "
            "the probes at that point (B and C: at A):\n\n| point | largest diff | at | FEM scale | ratio |\n|---|---|---|---|---|\n";
      for (const auto& [p, w] : f["worst"].items())
        md << "| " << p << " | " << mpa(w["largest_diff"]) << " | " << w["at"].get<std::string>() << " | " << mpa(w["fem_scale"]) << " ("
           << w["scale_from"].get<std::string>() << ") | "
           << (w["ratio"].is_number() ? format_number(100 * w["ratio"].get<double>(), 3) + " %" : std::string("-")) << " |\n";
    }
  }
  if (!r["notes"].empty()) {
    md << "\n## Notes\n\n";
    for (const auto& n : r["notes"]) md << "- " << n.get<std::string>() << "\n";
  }
  return md.str();
}

void write_report(const std::filesystem::path& json_path, const std::filesystem::path& markdown, const json& report) {
  check_output_path(json_path, "report JSON");
  check_output_path(markdown, "report Markdown");
  check_finite(report, "report");
  const std::string md = report_markdown(report);
  write_text_atomic(markdown, md);
  write_summary(json_path, report);  // last: its presence means the report is complete
}

}  // namespace tbc::post
