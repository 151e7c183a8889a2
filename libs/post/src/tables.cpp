// Tables: layer statistics, probe series, values at times, region averages.
#include "tbc/post/tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/format.hpp"
#include "tbc/core/packing.hpp"
#include "tbc/post/fields.hpp"

namespace tbc::post {
namespace {
// A table's value: a NaN or Inf is refused as the JSON tables refuse it (write_summary), naming
// the table and the cell, and nothing is written; a CSV never holds "nan".
std::string num(double v, const std::filesystem::path& csv, const std::string& where) {
  if (!std::isfinite(v))
    throw NumericalError(csv.string() + ": non-finite value (" + format_number(v, 10) + ") in result '" + where +
                         "' (the results file holds it); nothing written");
  return format_number(v, 10);
}
std::string layer_label(std::uint8_t l) {
  try {
    return layer_name(l);
  } catch (const InputError&) {
    return "layer" + std::to_string(l);
  }
}
}  // namespace

LayerStats layer_stats(const ResultsFile& res, std::size_t k, const std::vector<std::string>& fields) {
  LayerStats ls;
  ls.frame = k;
  ls.time = res.frame_info(k).time;
  const auto layer = res.layer(k);
  const auto& r = res.particles().radius;
  for (auto l : layer) ++ls.count[l];
  for (const auto& name : fields) {
    const FieldValues f = field(res, k, name);
    std::map<std::uint8_t, double> w, sum, wsum;
    for (std::size_t i = 0; i < layer.size(); ++i) {
      auto [it, fresh] = ls.stats[layer[i]].try_emplace(name, Stat{f.values[i], f.values[i], 0, 0});
      Stat& s = it->second;
      s.min = std::min(s.min, f.values[i]), s.max = std::max(s.max, f.values[i]);
      sum[layer[i]] += f.values[i];
      w[layer[i]] += r[i] * r[i], wsum[layer[i]] += r[i] * r[i] * f.values[i];
    }
    for (auto& [l, m] : ls.stats) {
      if (!m.count(name)) continue;
      m[name].mean = sum[l] / double(ls.count[l]);
      m[name].area_mean = wsum[l] / w[l];
    }
  }
  return ls;
}

void write_layer_csv(const std::filesystem::path& csv, const std::vector<LayerStats>& stats) {
  std::ostringstream os;
  os << "frame,time,layer,name,count,field,min,max,mean,area_mean\n";
  for (const auto& ls : stats)
    for (const auto& [l, m] : ls.stats)
      for (const auto& [f, s] : m) {
        const std::string at = "frame " + std::to_string(ls.frame) + ", layer " + layer_label(l) + ", field " + f + ", ";
        os << ls.frame << ',' << num(ls.time, csv, at + "time") << ',' << int(l) << ',' << layer_label(l) << ',' << ls.count.at(l) << ','
           << f << ',' << num(s.min, csv, at + "min") << ',' << num(s.max, csv, at + "max") << ',' << num(s.mean, csv, at + "mean") << ','
           << num(s.area_mean, csv, at + "area_mean") << '\n';
      }
  write_text_atomic(csv, os.str());
}

namespace {
nlohmann::json stats_json(const LayerStats& ls) {
  nlohmann::json layers = nlohmann::json::object();
  for (const auto& [l, m] : ls.stats) {
    nlohmann::json j = {{"label", l}, {"count", ls.count.at(l)}};
    for (const auto& [f, s] : m) j[f] = {{"min", s.min}, {"max", s.max}, {"mean", s.mean}, {"area_mean", s.area_mean}};
    layers[layer_label(l)] = j;
  }
  return layers;
}
}  // namespace

nlohmann::json layer_json(const std::vector<LayerStats>& stats) {
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& ls : stats) frames.push_back({{"frame", ls.frame}, {"time", ls.time}, {"layers", stats_json(ls)}});
  return {{"format", "tbc-post-layers"}, {"version", 1}, {"units", "Pa, s"}, {"frames", frames}};
}

void write_probe_csv(const std::filesystem::path& csv, const ResultsFile& res, const std::vector<std::string>& probes) {
  const auto names = probes.empty() ? res.probe_names() : probes;
  if (names.empty()) throw InputError(res.path().string() + ": the run has no probes");
  std::vector<ProbeSeries> all;
  for (const auto& n : names) all.push_back(res.read_probe(n));  // all read (and checked) before writing
  std::vector<std::string> cols;
  for (const auto& p : all)
    for (const auto& [k, v] : p.series)
      if (k != "time" && std::find(cols.begin(), cols.end(), k) == cols.end()) cols.push_back(k);
  std::ostringstream os;
  os << "probe,particle,time";
  for (const auto& c : cols) os << ',' << c;
  os << '\n';
  for (const auto& p : all)
    for (std::size_t i = 0; i < p.series.at("time").size(); ++i) {
      const std::string at = "probe " + p.name + ", row " + std::to_string(i) + ", ";
      os << p.name << ',' << p.particle << ',' << num(p.series.at("time")[i], csv, at + "time");
      for (const auto& c : cols) {
        os << ',';
        if (p.series.count(c)) os << num(p.series.at(c)[i], csv, at + c);
      }
      os << '\n';
    }
  write_text_atomic(csv, os.str());
}

nlohmann::json values_at_times(const ResultsFile& res, const std::vector<NamedTime>& times, const std::vector<std::string>& fields) {
  if (res.frames() == 0) throw IoError(res.path().string() + ": the file holds no frames");
  const double t0 = res.frame_info(0).time, t1 = res.frame_info(res.frames() - 1).time;
  const double tol = 1e-9 * std::max(1.0, std::abs(t1));
  for (const auto& t : times)
    if (t.time < t0 - tol || t.time > t1 + tol)
      throw InputError("--times " + t.name + "=" + format_number(t.time, 10) + ": outside the run's frames (t = " + format_number(t0, 10) + " .. " + format_number(t1, 10) + " s)");
  std::vector<ProbeSeries> probes;
  for (const auto& n : res.probe_names()) probes.push_back(res.read_probe(n));
  nlohmann::json out = {{"format", "tbc-post-values"}, {"version", 1}, {"source", res.path().string()},
                        {"units", "Pa, m, s"},
                        {"method", "probes: linear interpolation in time between frames; layers: the nearest frame"}};
  nlohmann::json pts = nlohmann::json::object();
  for (const auto& t : times) {
    const std::size_t k = res.nearest_frame(t.time);
    nlohmann::json j = {{"time", t.time}, {"frame", k}, {"frame_time", res.frame_info(k).time}};
    if (res.frame_info(k).temperature) j["temperature"] = *res.frame_info(k).temperature;
    nlohmann::json pj = nlohmann::json::object();
    for (const auto& p : probes) {
      const auto& tt = p.series.at("time");
      // Bracketing frames (times ascending).
      std::size_t b = std::size_t(std::lower_bound(tt.begin(), tt.end(), t.time) - tt.begin());
      b = std::clamp<std::size_t>(b, 1, std::max<std::size_t>(tt.size() - 1, 1));
      const std::size_t a = tt.size() > 1 ? b - 1 : 0;
      if (tt.size() == 1) b = 0;
      const double w = tt[b] > tt[a] ? std::clamp((t.time - tt[a]) / (tt[b] - tt[a]), 0.0, 1.0) : 0.0;
      nlohmann::json q = {{"particle", p.particle}, {"x", p.x}, {"y", p.y}};
      for (const auto& [name, v] : p.series)
        if (name != "time") q[name] = (1 - w) * v[a] + w * v[b];
      pj[p.name] = q;
    }
    j["probes"] = pj;
    j["layers"] = stats_json(layer_stats(res, k, fields));
    pts[t.name] = j;
  }
  out["points"] = pts;
  return out;
}

void write_region_csv(const std::filesystem::path& csv, const ResultsFile& res, const Region& reg, const std::vector<std::string>& fields) {
  const auto& p = res.particles();
  std::ostringstream os;
  os << "frame,time,count";
  for (const auto& f : fields) os << ',' << f;
  os << '\n';
  for (std::size_t k = 0; k < res.frames(); ++k) {
    const auto layer = res.layer(k);
    os << k << ',' << num(res.frame_info(k).time, csv, "frame " + std::to_string(k) + ", time");
    bool first = true;
    for (const auto& f : fields) {
      const RegionMean m = region_mean(p.x, p.y, p.radius, layer, field(res, k, f).values, reg);
      if (first && m.count == 0)
        throw InputError("--region: no particle in the box" + std::string(reg.layer ? " of that layer" : "") + " at frame " + std::to_string(k));
      if (first) os << ',' << m.count;
      first = false;
      os << ',' << num(m.mean, csv, "frame " + std::to_string(k) + ", " + f);
    }
    os << '\n';
  }
  write_text_atomic(csv, os.str());
}

}  // namespace tbc::post
