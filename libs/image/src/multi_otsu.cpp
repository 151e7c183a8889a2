// Multi-level Otsu by dynamic programming over cumulative histogram sums.
// Between-class variance = sum_k S_k^2 / W_k - mu^2 (W_k class weight, S_k its first moment), so
// maximising it is maximising sum_k S_k^2 / W_k over contiguous classes: a shortest-path problem
// over the bins, solved exactly by best[k][j] = max_i best[k-1][i] + S(i,j)^2 / W(i,j).
#include "tbc/image/multi_otsu.hpp"

#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>

#include "tbc/core/errors.hpp"

namespace tbc {

OtsuLevels multi_otsu(const std::vector<double>& histogram, int classes) {
  const int L = static_cast<int>(histogram.size());
  if (classes < 2) throw InputError("multi-level Otsu: " + std::to_string(classes) + " classes; expected at least 2");
  int nonempty = 0;
  double total = 0;
  for (double h : histogram) {
    if (h < 0) throw InputError("multi-level Otsu: negative histogram count");
    nonempty += h > 0;
    total += h;
  }
  if (nonempty < classes)
    throw InputError("multi-level Otsu: the image has " + std::to_string(nonempty) + " grey level(s); " +
                     std::to_string(classes) + " classes need at least as many");
  // Cumulative weight and first moment: W[j] = sum_{v<j} p_v, S[j] = sum_{v<j} v p_v.
  std::vector<double> W(L + 1, 0), S(L + 1, 0);
  for (int v = 0; v < L; ++v) {
    W[v + 1] = W[v] + histogram[v] / total;
    S[v + 1] = S[v] + v * histogram[v] / total;
  }
  // A class [i, j) of bins; empty classes are forbidden (weight 0).
  auto term = [&](int i, int j) {
    const double w = W[j] - W[i];
    if (w <= 0) return -std::numeric_limits<double>::infinity();
    const double s = S[j] - S[i];
    return s * s / w;
  };
  const double ninf = -std::numeric_limits<double>::infinity();
  // best[k][j]: best sum for the first j bins split into k+1 classes; arg[k][j]: start of the last.
  std::vector<std::vector<double>> best(classes, std::vector<double>(L + 1, ninf));
  std::vector<std::vector<int>> arg(classes, std::vector<int>(L + 1, 0));
  for (int j = 1; j <= L; ++j) best[0][j] = term(0, j);
  for (int k = 1; k < classes; ++k)
    for (int j = k + 1; j <= L; ++j)
      for (int i = k; i < j; ++i) {
        if (best[k - 1][i] == ninf) continue;
        const double v = best[k - 1][i] + term(i, j);
        if (v > best[k][j]) {
          best[k][j] = v;
          arg[k][j] = i;
        }
      }
  OtsuLevels out;
  std::vector<int> starts(classes + 1, 0);
  starts[classes] = L;
  for (int k = classes - 1, j = L; k >= 1; --k) {
    starts[k] = arg[k][j];
    j = starts[k];
  }
  // Where a threshold falls in an empty stretch of bins, any place in it gives the same variance:
  // put it in the middle, between the last filled bin below and the first filled bin above.
  for (int k = 1; k < classes; ++k) {
    int lo = starts[k] - 1, hi = starts[k];
    while (lo > starts[k - 1] && histogram[lo] == 0) --lo;
    while (hi < starts[k + 1] - 1 && histogram[hi] == 0) ++hi;
    starts[k] = (lo + hi) / 2 + 1;
  }
  const double mu = S[L];
  out.between_variance = best[classes - 1][L] - mu * mu;
  for (int k = 0; k < classes; ++k) {
    const int i = starts[k], j = starts[k + 1];
    const double w = W[j] - W[i];
    out.class_shares.push_back(w);
    out.class_means.push_back(w > 0 ? (S[j] - S[i]) / w : 0.5 * (i + j - 1));
    if (k + 1 < classes) out.thresholds.push_back(j - 1);  // last bin of class k
  }
  return out;
}

OtsuLevels multi_otsu(const cv::Mat& grey8, int classes, const cv::Mat& mask) {
  if (grey8.empty() || grey8.type() != CV_8UC1) throw InputError("multi-level Otsu: expected an 8-bit one-channel image");
  std::vector<double> hist(256, 0);
  for (int r = 0; r < grey8.rows; ++r) {
    const auto* p = grey8.ptr<std::uint8_t>(r);
    const auto* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < grey8.cols; ++c)
      if (!m || m[c]) hist[p[c]] += 1;
  }
  return multi_otsu(hist, classes);
}

int otsu_class(const OtsuLevels& levels, int v) {
  int k = 0;
  while (k < static_cast<int>(levels.thresholds.size()) && v > levels.thresholds[k]) ++k;
  return k;
}

}  // namespace tbc
