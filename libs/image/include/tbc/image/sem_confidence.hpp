// How far a segmentation can be trusted: four criteria a coating scientist checks by eye, each a
// number with its threshold. sem2mesh refuses a segmentation that fails one of them (pure noise, a
// grey ramp, a checkerboard, an image the wrong way up) unless told to accept it.
//   separation   between-layer over within-layer grey variance of BC, TGO and TC (pores left out):
//                layers must differ in grey more than their own noise (Fisher/Otsu ratio).
//   layer_order  grey of the top coat minus grey of the bond coat: in backscatter contrast the ceramic
//                top coat (zirconia, rare-earth silicate) is brighter than the bond coat (NiCoCrAlY,
//                silicon) in every bundled image; an image the wrong way up reads negative.
//   tgo_dark     grey of the top coat minus grey of the TGO: the oxide is a dark band under the top coat.
//   continuity   share of the columns where the TGO/TC interface is a grey step (4 rows either side,
//                at least 10 grey levels and one standard deviation of the noise apart): a real
//                interface runs across the width, one traced through noise or a ramp does not.
//   outer_layers smaller mean thickness of TC and BC as a share of the height: neither is empty.
#pragma once
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "tbc/image/sem_segment.hpp"

namespace tbc {

struct ConfidenceCriterion {
  std::string name;       ///< key in labels.json "confidence"
  double value = 0;       ///< measured
  double threshold = 0;   ///< least value accepted
  std::string meaning;    ///< what a failure means, for the message
  bool pass() const { return value >= threshold; }
};

struct SemConfidence {
  std::vector<ConfidenceCriterion> criteria;
  /// Smallest value / threshold over the criteria with a positive threshold (>= 1: all pass).
  double score = 0;
  bool pass() const;
};

/// Measures the criteria on the (turned) grey image and its segmentation.
SemConfidence assess_segmentation(const cv::Mat& grey, const Segmentation& s);

/// {"score":..., "pass":..., "<name>": {"value":..., "threshold":..., "pass":...}, ...}
nlohmann::json confidence_json(const SemConfidence& c);

/// "<source>: segmentation not trusted: <name> = v (need >= t): <meaning>; ..." for every failed criterion.
std::string confidence_failure(const SemConfidence& c, const std::string& source);

}  // namespace tbc
