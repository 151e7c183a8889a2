// Synthetic SEM cross-sections of a TBC with known ground truth, deterministic by seed: banded
// layers (BC at the bottom, TGO, porous TC on top) with sinusoidal or random-rough interfaces,
// flattened splat-like pores in the TC, a point-spread blur, a left-to-right brightness drift and
// signal-dependent SEM-like noise. Lengths in pixels; the caller states the pixel size.
#pragma once
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace tbc {

/// What to draw. Grey levels are 8-bit; rows count from the top of the image.
struct SyntheticSemOptions {
  int width = 512, height = 512;    ///< image size [px]
  std::uint64_t seed = 1;           ///< same seed, same image
  double pore_level = 30;           ///< grey level of pores
  double tgo_level = 90;            ///< grey level of the oxide
  double bc_level = 150;            ///< grey level of the bond coat
  double tc_level = 200;            ///< grey level of the top coat
  double interface_row = 0.62;      ///< mean BC/TGO interface, as a fraction of the height from the top
  double tgo_thickness = 32;        ///< vertical oxide thickness [px]
  double amplitude = 16;            ///< interface amplitude [px] (sinusoid, or RMS of the rough profile)
  double wavelength = 256;          ///< sinusoid wavelength [px] (rough: the longest wavelength)
  bool rough = false;               ///< random-rough (sum of random-phase harmonics) instead of a sinusoid
  double porosity = 0.08;           ///< target pore share of the TC area
  double pore_radius = 5;           ///< mean pore half-height [px]; pores are 2.5x wider than high
  double blur_sigma = 1.0;          ///< Gaussian point-spread function [px]
  double drift = 0;                 ///< relative brightness change from the left edge to the right
  double noise_sigma = 0;           ///< noise [grey levels] at grey 128, scaled by sqrt(level / 128)
};

/// A synthetic image and its truth.
struct SyntheticSem {
  cv::Mat image;                    ///< CV_8UC1 grey image
  cv::Mat truth;                    ///< CV_8UC1 labels: 0 pore, 1 BC, 2 TGO, 3 TC
  std::vector<double> bc_tgo_row;   ///< BC/TGO interface per column [rows from the top, sub-pixel]
  std::vector<double> tgo_tc_row;   ///< TGO/TC interface per column
  double tc_porosity = 0;           ///< pore pixels / (TC + pore pixels) in the truth
};

/// Draws a synthetic SEM image. Throws InputError on nonsensical options (sizes, levels).
SyntheticSem make_synthetic_sem(const SyntheticSemOptions& opt);

}  // namespace tbc
