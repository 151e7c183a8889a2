// Synthetic SEM generator: the truth is rasterised at pixel centres, then the grey image is drawn
// from it (levels, blur, drift, noise), so the truth is exactly what a perfect segmentation returns.
// Pores are placed by rejection until the target porosity is reached, clear of the TGO by 3 px so
// that every pore is a top-coat pore.
#include "tbc/image/synthetic_sem.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "tbc/core/errors.hpp"
#include "tbc/core/packing.hpp"

namespace tbc {

SyntheticSem make_synthetic_sem(const SyntheticSemOptions& o) {
  if (o.width < 16 || o.height < 16)
    throw InputError("synthetic SEM: " + std::to_string(o.width) + "x" + std::to_string(o.height) + " px; expected at least 16x16");
  if (!(o.tgo_thickness > 0) || !(o.wavelength > 0) || o.amplitude < 0 || o.porosity < 0 || o.porosity > 0.5 ||
      !(o.pore_radius > 0) || o.noise_sigma < 0 || o.blur_sigma < 0)
    throw InputError("synthetic SEM: thickness, wavelength and pore radius must be > 0, porosity in [0, 0.5]");
  const int W = o.width, H = o.height;
  std::mt19937_64 rng(o.seed);
  SyntheticSem s;
  s.bc_tgo_row.resize(W);
  s.tgo_tc_row.resize(W);
  // Interface profile: one sinusoid, or 6 harmonics of the longest wavelength with random phases
  // and amplitudes falling as 1/k, scaled to the requested RMS.
  std::vector<double> amp, phase;
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  if (o.rough) {
    double rms2 = 0;
    for (int k = 1; k <= 6; ++k) {
      amp.push_back((0.5 + uni(rng)) / k);
      phase.push_back(2 * M_PI * uni(rng));
      rms2 += 0.5 * amp.back() * amp.back();
    }
    for (double& a : amp) a *= o.amplitude / std::sqrt(rms2);
  }
  const double base = o.interface_row * H;
  for (int c = 0; c < W; ++c) {
    const double x = c + 0.5;
    double y = 0;
    if (o.rough)
      for (std::size_t k = 0; k < amp.size(); ++k) y += amp[k] * std::sin(2 * M_PI * (k + 1) * x / o.wavelength + phase[k]);
    else
      y = o.amplitude * std::sin(2 * M_PI * x / o.wavelength);
    s.bc_tgo_row[c] = base + y;
    s.tgo_tc_row[c] = base + y - o.tgo_thickness;
  }
  s.truth = cv::Mat(H, W, CV_8UC1);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) {
      const double y = r + 0.5;
      s.truth.at<std::uint8_t>(r, c) = y > s.bc_tgo_row[c] ? kBondCoat : (y > s.tgo_tc_row[c] ? kOxide : kTopCoat);
    }
  // Pores: flattened ellipses fully inside the TC, at least 3 px above the oxide.
  const double tc_area = cv::countNonZero(s.truth == kTopCoat);
  std::exponential_distribution<double> rad(1.0 / o.pore_radius);
  int pores = 0;
  for (int attempt = 0; attempt < 100000 && pores < o.porosity * tc_area; ++attempt) {
    const double ry = std::clamp(rad(rng), 1.5, 3.0 * o.pore_radius), rx = 2.5 * ry;
    const double cx = uni(rng) * W, cy = uni(rng) * H;
    const int c0 = std::max(0, int(cx - rx) - 1), c1 = std::min(W - 1, int(cx + rx) + 1);
    const int r0 = std::max(0, int(cy - ry) - 1), r1 = std::min(H - 1, int(cy + ry) + 1);
    bool clear = true;
    for (int c = c0; c <= c1 && clear; ++c) clear = (r1 + 3.0 < s.tgo_tc_row[c]);
    if (!clear) continue;
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const double dx = (c + 0.5 - cx) / rx, dy = (r + 0.5 - cy) / ry;
        auto& t = s.truth.at<std::uint8_t>(r, c);
        if (dx * dx + dy * dy <= 1 && t == kTopCoat) {
          t = kPore;
          ++pores;
        }
      }
  }
  s.tc_porosity = tc_area > 0 ? pores / tc_area : 0;
  // Grey image: levels, blur, drift, noise.
  const double level[4] = {o.pore_level, o.bc_level, o.tgo_level, o.tc_level};
  cv::Mat img(H, W, CV_32FC1);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) img.at<float>(r, c) = static_cast<float>(level[s.truth.at<std::uint8_t>(r, c)]);
  if (o.blur_sigma > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), o.blur_sigma);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) {
      double v = img.at<float>(r, c) * (1.0 + o.drift * ((c + 0.5) / W - 0.5));
      if (o.noise_sigma > 0) v += o.noise_sigma * std::sqrt(std::max(v, 1.0) / 128.0) * gauss(rng);
      img.at<float>(r, c) = static_cast<float>(v);
    }
  img.convertTo(s.image, CV_8UC1);  // rounds and saturates to 0..255
  return s;
}

}  // namespace tbc
