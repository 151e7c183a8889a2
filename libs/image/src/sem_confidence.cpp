// Confidence criteria of a segmentation (tbc/image/sem_confidence.hpp). Thresholds were set from
// the bundled synthetic image, the synthetic test images, the four NASA EBC images and the refused
// cases (noise, ramp, checkerboard, upside-down): docs/sem2mesh.md, "Confidence".
#include "tbc/image/sem_confidence.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tbc/core/packing.hpp"

namespace tbc {

namespace {
constexpr double kMinSeparation = 1.0;     // between / within grey variance
constexpr double kMinOrder = 10.0;         // grey levels, TC minus BC
constexpr double kMinTgoDark = 10.0;       // grey levels, TC minus TGO
constexpr double kMinContinuity = 0.60;    // share of the columns
constexpr int kStepRows = 4;               // rows averaged either side of the TGO/TC interface
constexpr double kMinStep = 10;            // grey levels between them
constexpr double kMinLayerShare = 0.02;    // share of the height, TC and BC
}  // namespace

bool SemConfidence::pass() const {
  return std::all_of(criteria.begin(), criteria.end(), [](const ConfidenceCriterion& c) { return c.pass(); });
}

SemConfidence assess_segmentation(const cv::Mat& grey, const Segmentation& s) {
  const int W = s.labels.cols, H = s.labels.rows;
  // Grey statistics per layer (pores left out).
  double n[4] = {0, 0, 0, 0}, sum[4] = {0, 0, 0, 0}, sq[4] = {0, 0, 0, 0};
  for (int r = 0; r < H; ++r) {
    const auto* l = s.labels.ptr<std::uint8_t>(r);
    const auto* g = grey.ptr<std::uint8_t>(r);
    for (int x = 0; x < W; ++x) {
      const int k = l[x];
      if (k < kBondCoat || k > kTopCoat) continue;
      n[k] += 1;
      sum[k] += g[x];
      sq[k] += double(g[x]) * g[x];
    }
  }
  double total = 0, all = 0, within = 0, mean[4] = {0, 0, 0, 0};
  for (int k = kBondCoat; k <= kTopCoat; ++k) {
    total += n[k];
    all += sum[k];
    if (n[k] > 0) {
      mean[k] = sum[k] / n[k];
      within += sq[k] - n[k] * mean[k] * mean[k];
    }
  }
  double between = 0;
  if (total > 0) {
    all /= total;
    for (int k = kBondCoat; k <= kTopCoat; ++k) between += n[k] * (mean[k] - all) * (mean[k] - all);
  }
  const double separation = within > 0 ? between / within : (between > 0 ? 1e9 : 0.0);

  // Continuity: share of the columns where the TGO/TC interface is a grey step, the mean of
  // kStepRows rows above it (clear of the blurred edge by one row) against as many below it
  // differing by kMinStep grey levels or more (and by the noise, below). A traced boundary through noise, a ramp or a
  // checkerboard has no such step in many columns.
  // The step must also stand out of the pixel noise: one standard deviation of the difference of
  // two such means (in-layer grey noise, pores left out).
  const double noise = total > 0 ? std::sqrt(std::max(0.0, within) / total) : 0.0;
  const double min_step = std::max(kMinStep, noise * std::sqrt(2.0 / kStepRows));
  int stepped = 0;
  for (int x = 0; x < W; ++x) {
    const int y = s.tgo_top[x];
    double up = 0, down = 0;
    int nu = 0, nd = 0;
    for (int r = y - 1 - kStepRows; r < y - 1; ++r)
      if (r >= 0) up += grey.ptr<std::uint8_t>(r)[x], ++nu;
    for (int r = y + 1; r < y + 1 + kStepRows; ++r)
      if (r < H) down += grey.ptr<std::uint8_t>(r)[x], ++nd;
    if (nu > 0 && nd > 0 && std::abs(up / nu - down / nd) >= min_step) ++stepped;
  }
  const double continuity = W > 0 ? double(stepped) / W : 0.0;

  // Mean thicknesses of top coat and bond coat as shares of the height (the oxide may be thin:
  // segment_sem already refuses one under 1 px).
  double tc = 0, bc = 0;
  for (int x = 0; x < W; ++x) {
    tc += s.tgo_top[x];
    bc += H - s.bc_top[x];
  }
  const double thinnest = std::min(tc, bc) / (double(W) * H);

  SemConfidence c;
  c.criteria = {
      {"separation", separation, kMinSeparation,
       "the layers' grey levels (BC " + std::to_string(int(std::lround(mean[kBondCoat]))) + ", TGO " +
           std::to_string(int(std::lround(mean[kOxide]))) + ", TC " + std::to_string(int(std::lround(mean[kTopCoat]))) +
           ") differ less than the grey noise inside each layer (between/within variance)"},
      {"layer_order", mean[kTopCoat] - mean[kBondCoat], kMinOrder,
       "the top layer is not brighter than the bottom one, as a ceramic top coat is over a metal or silicon bond "
       "coat in backscatter contrast; is the image the wrong way up (--orientation top)?"},
      {"tgo_dark", mean[kTopCoat] - mean[kOxide], kMinTgoDark,
       "the band between top coat and bond coat is not darker than the top coat, as an oxide is"},
      {"continuity", continuity, kMinContinuity,
       "the TGO/TC interface is not a grey step in enough columns: it does not run continuously across the width"},
      {"outer_layers", thinnest, kMinLayerShare,
       "the top coat or the bond coat is (almost) empty: the other layers take the whole image"},
  };
  c.score = 1e9;
  for (const auto& k : c.criteria)
    if (k.threshold > 0) c.score = std::min(c.score, k.value / k.threshold);
  return c;
}

nlohmann::json confidence_json(const SemConfidence& c) {
  nlohmann::json j;
  j["pass"] = c.pass();
  j["score"] = c.score;
  for (const auto& k : c.criteria) j[k.name] = {{"value", k.value}, {"threshold", k.threshold}, {"pass", k.pass()}};
  return j;
}

std::string confidence_failure(const SemConfidence& c, const std::string& source) {
  std::ostringstream m;
  m << source << ": segmentation not trusted:";
  const char* sep = " ";
  for (const auto& k : c.criteria)
    if (!k.pass()) {
      m << sep << k.name << " = " << k.value << " (need >= " << k.threshold << "): " << k.meaning;
      sep = "; ";
    }
  return m.str();
}

}  // namespace tbc
