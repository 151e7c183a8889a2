// The FEM table over several runs (fem_table.hpp). Each run's report already holds the differences
// at the probes (report.cpp, `fem`); this gathers them on one scale per cycle point so that the
// configurations can be read side by side, including the probes that look bad.
#include "tbc/post/fem_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/version.hpp"

namespace tbc::post {
namespace {

using nlohmann::json;

std::string percent(double ratio) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << 100 * ratio << " %";
  return os.str();
}

std::string signed_percent(const json& v) {
  if (!v.is_number()) return "-";
  std::ostringstream os;
  os.setf(std::ios::fixed | std::ios::showpos);
  os.precision(1);
  os << 100 * v.get<double>();
  return os.str();
}

/// The cycle points of a report in time order (report.points is keyed by name).
std::vector<std::string> points_in_time_order(const json& report) {
  std::vector<std::pair<double, std::string>> pts;
  if (!report.contains("points") || !report["points"].is_object()) return {};
  for (const auto& [name, p] : report["points"].items())
    if (p.is_object() && p.contains("time") && p["time"].is_number()) pts.emplace_back(p["time"].get<double>(), name);
  std::sort(pts.begin(), pts.end());
  std::vector<std::string> names;
  for (const auto& [t, n] : pts) names.push_back(n);
  return names;
}

json run_configuration(const json& report) {
  const json& fem = report["fem"];
  const json run = report.value("run", json::object());
  json c = {{"plane", fem.value("plane", json(nullptr))}, {"creep", fem.value("creep", json(nullptr))}};
  for (const char* k : {"particles_requested", "seed", "effects", "creep_stress", "creep_rotation", "creep_calibration",
                        "step_tolerance", "probe_radius", "probe_fit_radius", "grading"})
    if (run.contains(k)) c[k] = run[k];
  c["fem_element_size"] = fem.value("element_size", json(nullptr));
  c["fem_source"] = fem.value("source", json(nullptr));
  return c;
}

/// Per probe, the signed differences of sigma_xx and sigma_yy as fractions of the point's scale.
json probe_ratios(const json& fem, const std::string& point, double scale) {
  json out = json::object();
  for (const auto& [probe, pj] : fem["probes"].items()) {
    if (!pj.contains(point)) continue;
    json r = json::object();
    for (const char* c : {"sigma_xx", "sigma_yy"}) {
      const json& d = pj[point]["diff"][c];
      r[c] = d.is_number() && scale > 0 ? json(d.get<double>() / scale) : json(nullptr);
    }
    out[probe] = r;
  }
  return out;
}

}  // namespace

json fem_table_json(const std::vector<std::pair<std::string, json>>& reports, const std::vector<std::string>& sources,
                    const FemTableOptions& o) {
  json cases = json::array();
  double overall = -1;
  std::string overall_at;
  int within_bound = 0, within_goal = 0, entries = 0;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const auto& [name, r] = reports[i];
    const std::string src = i < sources.size() ? sources[i] : name;
    if (!r.is_object() || !r.contains("fem") || !r["fem"].is_object() || !r["fem"].contains("worst"))
      throw InputError(src + ": no `fem` block with `worst` (a report written by post report --fem)");
    const json& fem = r["fem"];
    json points = json::array();
    for (const auto& p : points_in_time_order(r)) {
      if (!fem["worst"].contains(p)) continue;
      const json& w = fem["worst"][p];
      if (!w["ratio"].is_number()) throw InputError(src + ": fem.worst." + p + ".ratio: expected a number (the FEM scale is 0)");
      const double ratio = w["ratio"].get<double>();
      ++entries;
      within_bound += ratio <= o.bound;
      within_goal += ratio <= o.goal;
      if (ratio > overall) overall = ratio, overall_at = name + " " + p + " " + w["at"].get<std::string>();
      points.push_back({{"point", p},
                        {"ratio", ratio},
                        {"at", w["at"]},
                        {"largest_diff", w["largest_diff"]},
                        {"fem_scale", w["fem_scale"]},
                        {"scale_from", w["scale_from"]},
                        {"probes", probe_ratios(fem, p, w["fem_scale"].get<double>())}});
    }
    if (points.empty()) throw InputError(src + ": fem.worst holds none of the report's cycle points");
    cases.push_back({{"name", name}, {"report", src}, {"configuration", run_configuration(r)}, {"points", points}});
  }
  return {{"format", "tbc-fem-table"},
          {"version", 1},
          {"post_version", tbc::version()},
          {"measure", "largest |ours - FEM| of sigma_xx and sigma_yy over the probes, over the FEM's largest |sigma_xx|, "
                      "|sigma_yy| over the probes at the point (B, C and a stress-free D: at A)"},
          {"bound", o.bound},
          {"goal", o.goal},
          {"worst", {{"ratio", overall}, {"at", overall_at}}},
          {"entries", entries},
          {"within_bound", within_bound},
          {"within_goal", within_goal},
          {"cases", cases}};
}

std::string fem_table_markdown(const json& t) {
  std::ostringstream md;
  md << "# The reference cell against the finite-element reference\n\n"
     << "Measure: " << t["measure"].get<std::string>() << ". Bound " << percent(t["bound"].get<double>()) << ", goal "
     << percent(t["goal"].get<double>()) << ". Within the bound: " << t["within_bound"].get<int>() << " of " << t["entries"].get<int>()
     << " (configuration, point) entries; within the goal: " << t["within_goal"].get<int>() << ". Worst: "
     << percent(t["worst"]["ratio"].get<double>()) << " (" << t["worst"]["at"].get<std::string>() << ").\n\n";
  md << "| configuration | plane | creep | point | worst | at | FEM scale [MPa] | within 5 % |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : t["cases"]) {
    const json& cf = c["configuration"];
    for (const auto& p : c["points"]) {
      std::ostringstream scale;
      scale.precision(4);
      scale << p["fem_scale"].get<double>() / 1e6 << " (" << p["scale_from"].get<std::string>() << ")";
      md << "| " << c["name"].get<std::string>() << " | " << (cf["plane"].is_string() ? cf["plane"].get<std::string>() : "?") << " | "
         << cf["creep"].dump() << " | " << p["point"].get<std::string>() << " | " << percent(p["ratio"].get<double>()) << " | "
         << p["at"].get<std::string>() << " | " << scale.str() << " | " << (p["ratio"].get<double>() <= t["bound"].get<double>() ? "yes" : "no")
         << " |\n";
    }
  }
  md << "\nEvery probe: ours - FEM of sigma_xx / sigma_yy in % of the point's FEM scale.\n";
  for (const auto& c : t["cases"]) {
    md << "\n## " << c["name"].get<std::string>() << "\n\n`" << c["report"].get<std::string>() << "`: " << c["configuration"].dump() << "\n\n";
    std::vector<std::string> probes;
    for (const auto& [n, v] : c["points"][0]["probes"].items()) probes.push_back(n);
    md << "| probe |";
    for (const auto& p : c["points"]) md << " " << p["point"].get<std::string>() << " sxx | " << p["point"].get<std::string>() << " syy |";
    md << "\n|---|";
    for (std::size_t k = 0; k < c["points"].size(); ++k) md << "---|---|";
    md << "\n";
    for (const auto& n : probes) {
      md << "| " << n << " |";
      for (const auto& p : c["points"]) {
        const json v = p["probes"].value(n, json::object());
        md << " " << signed_percent(v.value("sigma_xx", json(nullptr))) << " | " << signed_percent(v.value("sigma_yy", json(nullptr))) << " |";
      }
      md << "\n";
    }
  }
  return md.str();
}

}  // namespace tbc::post
