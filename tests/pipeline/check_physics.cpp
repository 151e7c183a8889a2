// Physical checks of the main job on a reduced cell (issue 7), from the files pipelines/tbc writes:
//   check_physics zero-at-D report.json          creep off: every probe stress and every layer
//                                                sigma_xx extreme at D within 1e-6 of the peak at A
//   check_physics relaxed-at-C report.json       creep on (n = 1): each probe component and von
//                                                Mises at C below 2 % of the largest probe value at A
//   check_physics residual-at-D report.json      cooling leaves residual stress: some probe value at D
//                                                above 10 % of the largest at A
//   check_physics symmetric a.h5 b.h5 report.json  sigma_xx about x = 6 um at A and D: the band means
//                                                (layer, 2 um of height) over x in [0, 4] against
//                                                [8, 12] um, within the scatter between two packing
//                                                seeds a and b (see symmetric())
//   check_physics converged coarse.json fine.json  halving the particle size changes every probe's
//                                                disc mean at A by less than its scatter (the larger
//                                                of the two runs' standard deviations)
// Prints each comparison; exit 1 if any fails, 2 for bad usage.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tbc/io/results_io.hpp"

namespace {

nlohmann::json load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return nlohmann::json::parse(in);
}

const char* kComponents[] = {"sigma_xx", "sigma_yy", "sigma_xy", "von_mises"};

/// Largest |probe value| (any component) at a cycle point, over the probes with particles.
double probe_peak(const nlohmann::json& r, const char* point) {
  double m = 0;
  for (const auto& [name, p] : r["probes"].items())
    if (p[point]["count"].get<int>() > 0)
      for (const char* c : kComponents) m = std::max(m, std::abs(p[point][c].get<double>()));
  return m;
}

int zero_at_D(const nlohmann::json& r) {
  const double peak = probe_peak(r, "A");
  double worst = 0;
  for (const auto& [name, p] : r["probes"].items())
    if (p["D"]["count"].get<int>() > 0)
      for (const char* c : kComponents) worst = std::max(worst, std::abs(p["D"][c].get<double>()));
  double layer_peak = 0, layer_worst = 0;
  for (const auto& [name, l] : r["layers"].items())
    for (const char* k : {"sigma_xx_min", "sigma_xx_max"}) {
      layer_peak = std::max(layer_peak, std::abs(l["A"][k].get<double>()));
      layer_worst = std::max(layer_worst, std::abs(l["D"][k].get<double>()));
    }
  std::printf("zero at D: probes %.3g of the peak at A (%.4g MPa), layer extremes %.3g of theirs; limit 1e-6\n",
              worst / peak, peak / 1e6, layer_worst / layer_peak);
  return worst <= 1e-6 * peak && layer_worst <= 1e-6 * layer_peak ? 0 : 1;
}

int relaxed_at_C(const nlohmann::json& r) {
  const double peak = probe_peak(r, "A");
  int bad = 0;
  for (const auto& [name, p] : r["probes"].items()) {
    if (p["C"]["count"].get<int>() == 0) continue;
    for (const char* c : kComponents) {
      const double v = std::abs(p["C"][c].get<double>());
      if (v > 0.02 * peak) {
        std::printf("  %s %s at C: %.4g MPa > 2 %% of %.4g MPa\n", name.c_str(), c, v / 1e6, peak / 1e6);
        ++bad;
      }
    }
  }
  const double c_peak = probe_peak(r, "C");
  std::printf("relaxed at C: largest probe value %.4g MPa = %.3g of the largest at A (%.4g MPa); limit 0.02\n",
              c_peak / 1e6, c_peak / peak, peak / 1e6);
  return bad ? 1 : 0;
}

int residual_at_D(const nlohmann::json& r) {
  const double a = probe_peak(r, "A"), d = probe_peak(r, "D");
  std::printf("residual at D: largest probe value %.4g MPa = %.3g of the largest at A; needs > 0.1\n", d / 1e6, d / a);
  return d > 0.1 * a ? 0 : 1;
}

/// Mean sigma_xx per (layer, 2 um height band) over x in [0, 4] um (side 0) and [8, 12] um (side 1).
std::map<std::tuple<int, int, int>, double> band_means(const std::string& path, std::size_t frame) {
  const tbc::ResultsFile f(path);
  const auto& P = f.particles();
  const tbc::Frame fr = f.read_frame(frame, {"sxx"});
  const auto& s = fr.field("sxx");
  std::map<std::tuple<int, int, int>, std::pair<double, int>> acc;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const double x = P.x[p] * 1e6, y = P.y[p] * 1e6;
    const int side = x <= 4 ? 0 : x >= 8 ? 1 : -1;
    if (side < 0) continue;
    auto& a = acc[{fr.layer[p], int(y / 2), side}];
    a.first += s[p], ++a.second;
  }
  std::map<std::tuple<int, int, int>, double> m;
  for (const auto& [k, a] : acc)
    if (a.second >= 5) m[k] = a.first / a.second;
  return m;
}

/// Symmetry about x = 6 um within the statistical scatter: the left-right differences of the band
/// means of run a (and of run b, another packing seed) against the differences between the two
/// runs' band means on the same side, which are differences of independent realisations too. A
/// symmetric field gives the same RMS for both; criterion: RMS(left - right) <= 1.5 RMS(a - b)
/// (with about 40 differences each, a ratio above 1.5 has a chance of about 1 % for equal scatter).
int symmetric(const std::string& a_path, const std::string& b_path, std::size_t frame) {
  const auto a = band_means(a_path, frame), b = band_means(b_path, frame);
  double lr = 0, seed = 0;
  int n_lr = 0, n_seed = 0;
  for (const auto& [k, va] : a) {
    const auto [layer, band, side] = k;
    if (side == 0 && a.count({layer, band, 1})) {
      lr += std::pow(va - a.at({layer, band, 1}), 2), ++n_lr;
      if (b.count({layer, band, 0}) && b.count({layer, band, 1}))
        lr += std::pow(b.at({layer, band, 0}) - b.at({layer, band, 1}), 2), ++n_lr;
    }
    if (b.count(k)) seed += std::pow(va - b.at(k), 2), ++n_seed;
  }
  const double rms_lr = std::sqrt(lr / std::max(n_lr, 1)), rms_seed = std::sqrt(seed / std::max(n_seed, 1));
  std::printf("symmetric about x = 6 um (frame %zu): RMS left - right %.4g MPa (%d), RMS between seeds %.4g MPa (%d), "
              "ratio %.3f; limit 1.5\n", frame, rms_lr / 1e6, n_lr, rms_seed / 1e6, n_seed, rms_lr / rms_seed);
  return n_lr > 10 && n_seed > 10 && rms_lr <= 1.5 * rms_seed ? 0 : 1;
}

int converged(const nlohmann::json& coarse, const nlohmann::json& fine) {
  int bad = 0;
  for (const auto& [name, p] : coarse["probes"].items()) {
    const auto& a = p["A"];
    const auto& b = fine["probes"][name]["A"];
    if (a["count"].get<int>() < 2 || b["count"].get<int>() < 2) {
      std::printf("  %s: too few particles to compare (%d, %d)\n", name.c_str(), a["count"].get<int>(), b["count"].get<int>());
      ++bad;
      continue;
    }
    // The disc means (where the report has the recovered values beside them): the quantity whose
    // scatter this check compares with. The recovered values are printed beside.
    const auto& am = a.contains("disc_mean") ? a["disc_mean"] : a;
    const auto& bm = b.contains("disc_mean") ? b["disc_mean"] : b;
    for (const char* c : kComponents) {
      if (!am.contains(c)) continue;
      const double d = std::abs(am[c].get<double>() - bm[c].get<double>());
      const double scatter = std::max(a["scatter"][c].get<double>(), b["scatter"][c].get<double>());
      std::printf("  %s %s at A: %.4g vs %.4g MPa, change %.3g MPa, scatter %.3g MPa (recovered: %.4g vs %.4g)%s\n", name.c_str(), c,
                  am[c].get<double>() / 1e6, bm[c].get<double>() / 1e6, d / 1e6, scatter / 1e6, a[c].get<double>() / 1e6,
                  b[c].get<double>() / 1e6, d < scatter ? "" : "  <-- beyond");
      bad += d < scatter ? 0 : 1;
    }
  }
  return bad ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "zero-at-D" && argc == 3) return zero_at_D(load(argv[2]));
    if (what == "relaxed-at-C" && argc == 3) return relaxed_at_C(load(argv[2]));
    if (what == "residual-at-D" && argc == 3) return residual_at_D(load(argv[2]));
    if (what == "symmetric" && argc == 5) {
      const auto r = load(argv[4]);
      int bad = 0;
      for (const char* pt : {"A", "D"}) bad += symmetric(argv[2], argv[3], r["points"][pt]["frame"].get<std::size_t>());
      return bad ? 1 : 0;
    }
    if (what == "converged" && argc == 4) return converged(load(argv[2]), load(argv[3]));
  } catch (const std::exception& e) {
    std::cerr << "check_physics: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: check_physics zero-at-D|relaxed-at-C|residual-at-D report.json | symmetric a.h5 b.h5 report.json | "
               "converged coarse.json fine.json\n";
  return 2;
}
