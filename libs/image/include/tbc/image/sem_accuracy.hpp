// Accuracy of a segmentation's oxide band against a hand-made oxide mask (the NASA EBC masks:
// nonzero = oxide or a crack in it), a comparison overlay, the tuning constants by name (for
// sweeps and cross-validation) and the leave-one-out choice of those constants.
#pragma once
#include <string>
#include <vector>

#include "tbc/image/sem_segment.hpp"

namespace tbc {

/// The oxide band (every pixel between the two interfaces, its pores and cracks included) against
/// the mask's oxide.
struct OxideScore {
  double iou = 0;              ///< intersection over union of band and mask
  double thickness = 0;        ///< band pixels / width [px]
  double truth_thickness = 0;  ///< mask pixels / width [px]
  double thickness_error = 0;  ///< (thickness - truth) / truth, signed
};

/// `truth`: CV_8UC1 of the segmentation's size, nonzero = oxide. Throws InputError on a size mismatch.
OxideScore score_oxide(const Segmentation& seg, const cv::Mat& truth);

/// Grey image tinted where band and mask agree (green), band only (red), mask only (blue), with the
/// two interfaces drawn (TGO/TC yellow, BC/TGO magenta).
cv::Mat oxide_comparison_overlay(const cv::Mat& grey, const Segmentation& seg, const cv::Mat& truth);

/// The tuning constants that may be set by name ("void_split", "void_weight", "texture_weight", ...).
std::vector<std::string> segment_param_names();
/// Sets one constant by name; InputError naming `name` and listing the valid names when unknown.
void set_segment_param(SegmentOptions& opt, const std::string& name, double value);
/// Sets one constant from "NAME=VALUE" (InputError naming the text when it is not of that form).
void set_segment_param_text(SegmentOptions& opt, const std::string& assignment);
double get_segment_param(const SegmentOptions& opt, const std::string& name);

/// Leave-one-out choice among candidate settings: scores[c][i] is candidate c on image i.
/// For each held-out image h, the candidate chosen on the others maximises the worst IoU among
/// those whose thickness errors all lie within `max_thickness_error`; if none does, the one with the
/// smallest worst thickness error. Ties go to the lower candidate index (put the default first).
struct LooChoice {
  int held_out = 0;        ///< image index
  int candidate = 0;       ///< chosen on the other images
  bool constraint_met = false;  ///< the chosen candidate met the thickness constraint on the others
  double train_worst_iou = 0, train_worst_thickness_error = 0;
};
std::vector<LooChoice> leave_one_out(const std::vector<std::vector<OxideScore>>& scores, double max_thickness_error = 0.05);

}  // namespace tbc
