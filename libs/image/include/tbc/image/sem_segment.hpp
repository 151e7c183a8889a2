// SEM cross-section -> layer labels (0 pore, 1 BC, 2 TGO, 3 TC). The two interfaces are found as
// optimal paths across the width (dynamic programming over columns, bounded slope): TGO/TC from the
// top-coat grey level against the rest (voids between top coat and oxide go with the top coat), then
// BC/TGO from the oxide and bond-coat grey levels plus a horizontal-edge term, or, where the two
// share one grey level, from the edge (a dark line's middle, not its flanks) and a texture fit
// (local gradient energy); oxide-grey matrix among small bright specks goes with the top coat. Pores are the
// dark connected components above a minimum area inside each layer. Grey levels come from
// multi-level Otsu (tbc/image/multi_otsu.hpp).
#pragma once
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tbc/image/multi_otsu.hpp"

namespace tbc {

/// Where the bond coat is in the input image; the output is always turned so that it is at the bottom.
enum class Orientation { kBcBottom, kBcTop, kBcLeft, kBcRight };

/// Parses "bottom", "top", "left", "right" (InputError listing the valid names otherwise).
Orientation parse_orientation(const std::string& name);
const char* orientation_name(Orientation o);

/// A grey image ready for segmentation.
struct SemImage {
  cv::Mat grey;                  ///< CV_8UC1, cropped and turned so that the BC is at the bottom
  std::string source;            ///< file name (for messages)
  int original_width = 0, original_height = 0;
  int bit_depth = 8;             ///< of the file: 8 or 16 (16-bit is stretched min..max to 8-bit)
  int channels = 1;              ///< of the file (colour is converted to grey)
  cv::Rect crop;                 ///< in the file's pixels, before turning
  Orientation orientation = Orientation::kBcBottom;
};

/// Reads an 8/16-bit grey or colour PNG/TIFF/JPEG, crops (pixels of the file; none: whole image)
/// and turns it. Throws IoError (missing, not an image) or InputError (empty, too small, one grey
/// level, crop outside the image), naming the file.
SemImage read_sem_image(const std::filesystem::path& path, std::optional<cv::Rect> crop = std::nullopt,
                        Orientation orientation = Orientation::kBcBottom);

/// Checks an in-memory grey image as read_sem_image does (size, one grey level).
void check_sem_image(const cv::Mat& grey, const std::string& source);

/// Tuning of the segmentation (defaults work for the synthetic and the NASA EBC images).
struct SegmentOptions {
  int classes = 4;               ///< multi-level Otsu classes (pores, oxide, bond coat, top coat)
  double smooth_sigma = 0;       ///< Gaussian denoising before classification [px]; 0: 1.5 px up to 1024 px of
                                 ///< the shorter side, growing as its square root beyond (3 px at 4096)
  int max_step = 3;              ///< largest jump of an interface between neighbouring columns [px]
  double step_penalty = 0.3;     ///< cost per pixel of jump (in misclassified-pixel units)
  double edge_weight = 4;        ///< weight of the horizontal-edge term on the BC/TGO interface
  double edge_gap = 0.02;        ///< edge-only mode: least TGO thickness, share of the height
  int min_pore_area = 9;         ///< smaller dark components are not pores (px)
  double pore_margin = 40;       ///< pores only in layers at least this much brighter than pores (grey)
  double void_weight = 0.5;      ///< TGO/TC fit: cost of a void pixel (darker than the oxide) counted as oxide
  double void_split = 0.2;       ///< TGO/TC fit: voids are darker than oxide - void_split (oxide - pore level)
  double texture_weight = 0.02;  ///< edge-only BC/TGO: weight per pixel of the texture region fit
  double speck_radius = 0.014;   ///< TGO/TC fit: pixels this near (share of the height) a small bright speck
                                 ///< weigh as voids (oxide-grey matrix among specks is not oxide); 0: off
  double speck_area = 6e-5;      ///< largest speck, share of the image area
  double valley_depth = 0.007;   ///< edge-only BC/TGO: half-width (share of the height) of a dark line between
                                 ///< oxide and bond coat; its middle, not its flanks, is the edge; 0: |d/dy|
};

/// Result of a segmentation; rows count from the top of the (turned) image.
struct Segmentation {
  cv::Mat labels;                ///< CV_8UC1, 0 pore, 1 BC, 2 TGO, 3 TC
  std::vector<int> tgo_top;      ///< per column: first TGO row (rows above are TC)
  std::vector<int> bc_top;       ///< per column: first BC row (rows in [tgo_top, bc_top) are TGO)
  OtsuLevels otsu;               ///< multi-level Otsu of the denoised image
  double level_pore = 0, level_tgo = 0, level_bc = 0, level_tc = 0;  ///< grey levels used
  std::string bc_tgo_method;     ///< "intensity+edge", or where oxide and bond coat share a grey level "edge+texture" (texture levels differ) or "edge"
  double bc_tgo_edge_contrast = 0;  ///< mean edge response on the BC/TGO path / median off it
  double texture_tgo = 0, texture_bc = 0;  ///< edge-only mode: texture levels (mean gradient magnitude)
};

/// Segments a grey image (BC at the bottom). Throws InputError naming `source` when no oxide band
/// is found (no TGO grey level and no BC/TGO edge).
Segmentation segment_sem(const cv::Mat& grey, const SegmentOptions& opt = {}, const std::string& source = "image");

/// Intersection over union of label `label` between two masks of the same size (1 if both lack it).
double label_iou(const cv::Mat& a, const cv::Mat& b, int label);

}  // namespace tbc
