// Multi-level Otsu thresholding (Liao, Chen & Chung 2001): the K-1 thresholds that maximise the
// between-class variance of a grey-level histogram, found exactly by dynamic programming over the
// histogram bins in O(K L^2) for L bins. OpenCV has only the two-class version (cv::THRESH_OTSU).
#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace tbc {

/// Result of a multi-level Otsu split of an 8-bit histogram into K classes.
struct OtsuLevels {
  std::vector<int> thresholds;      ///< K-1 grey levels; class k holds t[k-1] < v <= t[k] (like cv::threshold)
  std::vector<double> class_means;  ///< K mean grey levels, ascending
  std::vector<double> class_shares; ///< K shares of the pixels, summing to 1
  double between_variance = 0;      ///< the maximised between-class variance [grey^2]
};

/// Multi-level Otsu on a histogram (counts per grey level, any length L >= 2). `classes` >= 2 and at
/// most the number of non-empty bins, else InputError. Exact (global optimum); a threshold in an empty
/// stretch of bins is put in its middle.
OtsuLevels multi_otsu(const std::vector<double>& histogram, int classes);

/// Multi-level Otsu on an 8-bit one-channel image (optionally only where `mask` is non-zero).
OtsuLevels multi_otsu(const cv::Mat& grey8, int classes, const cv::Mat& mask = cv::Mat());

/// Class index (0..K-1) of grey level `v` under `levels`.
int otsu_class(const OtsuLevels& levels, int v);

}  // namespace tbc
