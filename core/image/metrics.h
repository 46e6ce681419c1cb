#pragma once
// Image metrics: PSNR, SSIM (Wang, Bovik, Sheikh & Simoncelli 2004: 11×11 Gaussian window,
// σ = 1.5, K1 = 0.01, K2 = 0.03, L = 1), mean and max absolute error. By default on
// sRGB-encoded values clamped to [0, 1], as image-quality tools treat PNG files; on linear
// values (peak 1 for PSNR) with `linear`. RGB channels, SSIM averaged over them.
#include <string>

#include "image/image_io.h"

namespace dof {

struct ImageMetrics {
  double psnr = 0.0;  // dB; +inf for identical images
  double ssim = 0.0;
  double mae = 0.0;
  double maxError = 0.0;
};

// Throws InputError when the sizes differ.
ImageMetrics compareImages(const ImageF& a, const ImageF& b, bool linear = false);
// One line: psnr=… ssim=… mae=… max=…
std::string formatMetrics(const ImageMetrics& m);
// |a − b| per pixel (mean over RGB, in the space compared), mapped through a false-colour
// scale from 0 to the largest error.
ImageF errorHeatmap(const ImageF& a, const ImageF& b, bool linear = false);
// The false-colour scale (dark blue → red → yellow) for t in [0, 1], linear RGB.
void falseColor(double t, float* rgb);

}  // namespace dof
