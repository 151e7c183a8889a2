// Tables from a results file: probe time series (CSV), per-layer min/max/mean of each stress
// component at each frame (CSV and JSON), values at named times (JSON) and region averages over
// time (CSV). Values in SI units (Pa, m, s); all files written atomically.
#pragma once
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tbc/io/results_io.hpp"
#include "tbc/post/halo.hpp"
#include "tbc/post/plots.hpp"

namespace tbc::post {

/// The stress quantities the layer table holds.
inline const std::vector<std::string> kStressFields = {"sxx", "syy", "sxy", "von_mises", "s1", "s2"};

/// Statistics of one quantity over the particles of one layer at one frame.
struct Stat {
  double min = 0, max = 0;
  double mean = 0;       ///< arithmetic mean over the particles
  double area_mean = 0;  ///< mean weighted by pi r^2 (the virial average of Zhou's stress)
};
/// Per-layer statistics of one frame: layer label -> count and field -> Stat.
struct LayerStats {
  std::size_t frame = 0;
  double time = 0;
  std::map<std::uint8_t, std::size_t> count;
  std::map<std::uint8_t, std::map<std::string, Stat>> stats;
};
/// Computes the per-layer statistics of the fields named at frame k (layers of the frame).
LayerStats layer_stats(const ResultsFile& results, std::size_t k, const std::vector<std::string>& fields = kStressFields);

/// CSV `frame,time,layer,name,count,field,min,max,mean,area_mean`, one row per frame, layer, field.
void write_layer_csv(const std::filesystem::path& csv, const std::vector<LayerStats>& stats);
/// JSON {"format": "tbc-post-layers", "frames": [{frame, time, layers: {BC: {count, sxx: {...}}}}]}.
nlohmann::json layer_json(const std::vector<LayerStats>& stats);

/// CSV `probe,particle,time,<series...>` (long format, one row per probe and frame).
void write_probe_csv(const std::filesystem::path& csv, const ResultsFile& results, const std::vector<std::string>& probes = {});

/// Values at the named times: probes interpolated linearly in time, layer statistics at the
/// nearest frame (its index and time given). Times outside the run are an InputError.
nlohmann::json values_at_times(const ResultsFile& results, const std::vector<NamedTime>& times,
                               const std::vector<std::string>& fields = kStressFields);

/// Area-weighted mean of each field over a region at every frame: CSV `frame,time,count,<field...>`.
void write_region_csv(const std::filesystem::path& csv, const ResultsFile& results, const Region& region,
                      const std::vector<std::string>& fields = kStressFields);

}  // namespace tbc::post
