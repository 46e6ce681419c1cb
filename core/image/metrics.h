#pragma once
// Image metrics: PSNR, SSIM (Wang, Bovik, Sheikh & Simoncelli 2004: 11×11 Gaussian window,
// σ = 1.5, K1 = 0.01, K2 = 0.03, L = 1), mean and max absolute error. By default on
// sRGB-encoded values clamped to [0, 1], as image-quality tools treat PNG files; on linear
// values (peak 1 for PSNR) with `linear`. RGB channels, SSIM averaged over them.
#include <string>
#include <vector>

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
// The temporal figure of a sequence: the PSNR of its frame-to-frame differences (F[k] − F[k−1])
// against the reference's (R[k] − R[k−1]), over every pair at once, in the space compared, peak
// 1: a method whose frames change as the reference's do scores +inf, whatever each frame's
// error; one that shimmers or crawls where the reference holds still scores low. Throws
// InputError where the frame counts or sizes differ or there are fewer than two frames.
double temporalPsnr(const std::vector<ImageF>& frames, const std::vector<ImageF>& reference,
                    bool linear = false);
// One line: psnr=… ssim=… mae=… max=…
std::string formatMetrics(const ImageMetrics& m);
// |a − b| per pixel (mean over RGB, in the space compared), mapped through a false-colour
// scale from 0 to the largest error.
ImageF errorHeatmap(const ImageF& a, const ImageF& b, bool linear = false);
// The false-colour scale (dark blue → red → yellow) for t in [0, 1], linear RGB.
void falseColor(double t, float* rgb);

}  // namespace dof
