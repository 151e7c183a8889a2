// Checks a report.json of `post report` (pipelines/tbc) for the keys scripts rely on (issue 7:
// "for scripts, keep these names"); prints every missing key and exits 1 if any.
//   check_report report.json
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: check_report report.json\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << argv[1] << ": cannot open\n";
    return 1;
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) {
    std::cerr << argv[1] << ": not valid JSON\n";
    return 1;
  }
  int missing = 0;
  auto need = [&](const nlohmann::json& node, const std::string& path, const std::string& key, bool number) {
    if (!node.is_object() || !node.contains(key) || (number && !node[key].is_number()) || (!number && node[key].is_null())) {
      std::cerr << "missing" << (number ? " number" : "") << ": " << path << key << "\n";
      ++missing;
      return false;
    }
    return true;
  };
  for (const char* k : {"probes", "layers", "stages", "points", "comparison", "notes", "run"}) need(j, "", k, false);
  for (int p = 1; p <= 6; ++p) {
    const std::string name = "P" + std::to_string(p);
    if (!need(j["probes"], "probes.", name, false)) continue;
    for (const char* pt : {"A", "B", "C", "D"}) {
      const std::string path = "probes." + name + ".";
      if (!need(j["probes"][name], path, pt, false)) continue;
      const auto& v = j["probes"][name][pt];
      need(v, path + pt + ".", "count", true);
      need(v, path + pt + ".", "scatter", false);
      // Values may be null only where no particle of the layer was within the radius.
      const bool empty = v.contains("count") && v["count"] == 0;
      for (const char* c : {"sigma_xx", "sigma_yy", "sigma_xy", "von_mises"})
        if (!empty) need(v, path + pt + ".", c, true);
        else if (!v.contains(c)) need(v, path + pt + ".", c, false);
    }
  }
  for (const char* l : {"BC", "TGO", "TC"}) {
    if (!need(j["layers"], "layers.", l, false)) continue;
    for (const char* pt : {"A", "B", "C", "D"}) {
      const std::string path = std::string("layers.") + l + "." + pt + ".";
      if (!need(j["layers"][l], std::string("layers.") + l + ".", pt, false)) continue;
      const auto& v = j["layers"][l][pt];
      for (const char* c : {"sigma_xx_min", "sigma_xx_max"}) need(v, path, c, true);
      for (const char* c : {"sigma_xx_min_at", "sigma_xx_max_at"})
        if (need(v, path, c, false)) need(v[c], path + c + ".", "x", true), need(v[c], path + c + ".", "y", true);
    }
  }
  for (const char* s : {"pack", "simulate", "post"})
    if (need(j["stages"], "stages.", s, false)) need(j["stages"][s], std::string("stages.") + s + ".", "seconds", true);
  need(j["stages"], "stages.", "total_seconds", true);
  if (missing) return 1;
  std::cout << argv[1] << ": all keys present\n";
  return 0;
}
