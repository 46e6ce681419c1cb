#include "image/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "base/error.h"

namespace dof {
namespace {

// The image in the space compared: one plane of doubles per channel.
std::vector<std::vector<double>> planes(const ImageF& image, bool linear) {
  std::vector<std::vector<double>> p(3, std::vector<double>(size_t(image.width) * image.height));
  for (size_t i = 0; i < p[0].size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = image.rgba[i * 4 + c];
      p[c][i] = linear ? double(v) : double(srgbEncode(v));
    }
  return p;
}

std::vector<double> gaussianWindow() {
  std::vector<double> w(11);
  double sum = 0;
  for (int i = 0; i < 11; ++i) sum += w[i] = std::exp(-((i - 5) * (i - 5)) / (2.0 * 1.5 * 1.5));
  for (double& v : w) v /= sum;
  return w;
}

// Separable Gaussian filter over the "valid" region (the window fully inside), as the
// reference implementation of Wang et al. does.
std::vector<double> filterValid(const std::vector<double>& in, int w, int h, int& ow, int& oh) {
  static const std::vector<double> g = gaussianWindow();
  ow = w - 10;
  oh = h - 10;
  std::vector<double> rows(size_t(ow) * h), out(size_t(ow) * oh);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int k = 0; k < 11; ++k) s += g[k] * in[size_t(y) * w + x + k];
      rows[size_t(y) * ow + x] = s;
    }
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int k = 0; k < 11; ++k) s += g[k] * rows[size_t(y + k) * ow + x];
      out[size_t(y) * ow + x] = s;
    }
  return out;
}

double ssimPlane(const std::vector<double>& a, const std::vector<double>& b, int w, int h) {
  if (w < 11 || h < 11) {
    // Smaller than one window: the global statistics over the whole plane.
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      ma += a[i];
      mb += b[i];
    }
    ma /= a.size();
    mb /= b.size();
    double va = 0, vb = 0, cov = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      va += (a[i] - ma) * (a[i] - ma);
      vb += (b[i] - mb) * (b[i] - mb);
      cov += (a[i] - ma) * (b[i] - mb);
    }
    va /= a.size();
    vb /= a.size();
    cov /= a.size();
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    return (2 * ma * mb + c1) * (2 * cov + c2) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
  }
  std::vector<double> aa(a.size()), bb(a.size()), ab(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    aa[i] = a[i] * a[i];
    bb[i] = b[i] * b[i];
    ab[i] = a[i] * b[i];
  }
  int ow = 0, oh = 0;
  const auto ma = filterValid(a, w, h, ow, oh), mb = filterValid(b, w, h, ow, oh);
  const auto saa = filterValid(aa, w, h, ow, oh), sbb = filterValid(bb, w, h, ow, oh),
             sab = filterValid(ab, w, h, ow, oh);
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0;
  for (size_t i = 0; i < ma.size(); ++i) {
    const double va = saa[i] - ma[i] * ma[i], vb = sbb[i] - mb[i] * mb[i],
                 cov = sab[i] - ma[i] * mb[i];
    sum += (2 * ma[i] * mb[i] + c1) * (2 * cov + c2) /
           ((ma[i] * ma[i] + mb[i] * mb[i] + c1) * (va + vb + c2));
  }
  return sum / ma.size();
}

void checkSameSize(const ImageF& a, const ImageF& b) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("the images differ in size: " + std::to_string(a.width) + "x" +
                     std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                     std::to_string(b.height));
}

}  // namespace

ImageMetrics compareImages(const ImageF& a, const ImageF& b, bool linear) {
  checkSameSize(a, b);
  const auto pa = planes(a, linear), pb = planes(b, linear);
  ImageMetrics m;
  double se = 0, ae = 0;
  const size_t n = pa[0].size();
  for (int c = 0; c < 3; ++c)
    for (size_t i = 0; i < n; ++i) {
      const double d = pa[c][i] - pb[c][i];
      se += d * d;
      ae += std::abs(d);
      m.maxError = std::max(m.maxError, std::abs(d));
    }
  const double mse = se / (3.0 * n);
  m.psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  m.mae = ae / (3.0 * n);
  for (int c = 0; c < 3; ++c) m.ssim += ssimPlane(pa[c], pb[c], a.width, a.height) / 3.0;
  return m;
}

double temporalPsnr(const std::vector<ImageF>& frames, const std::vector<ImageF>& reference,
                    bool linear) {
  if (frames.size() != reference.size() || frames.size() < 2)
    throw InputError(
        "a temporal figure needs two sequences of the same length, two frames or "
        "more (" +
        std::to_string(frames.size()) + " and " + std::to_string(reference.size()) + " frames)");
  double se = 0;
  size_t values = 0;
  checkSameSize(frames[0], reference[0]);
  auto previous = planes(frames[0], linear), previousRef = planes(reference[0], linear);
  for (size_t k = 1; k < frames.size(); ++k) {
    checkSameSize(frames[k], frames[0]);
    checkSameSize(reference[k], frames[0]);
    auto current = planes(frames[k], linear), currentRef = planes(reference[k], linear);
    for (int c = 0; c < 3; ++c)
      for (size_t i = 0; i < current[c].size(); ++i) {
        const double d = (current[c][i] - previous[c][i]) - (currentRef[c][i] - previousRef[c][i]);
        se += d * d;
      }
    values += 3 * current[0].size();
    previous = std::move(current);
    previousRef = std::move(currentRef);
  }
  const double mse = se / double(values);
  return mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
}

std::string formatMetrics(const ImageMetrics& m) {
  std::ostringstream s;
  s.precision(6);
  s << "psnr=" << m.psnr << " ssim=" << m.ssim << " mae=" << m.mae << " max=" << m.maxError;
  return s.str();
}

void falseColor(double t, float* rgb) {
  t = std::clamp(t, 0.0, 1.0);
  // Piecewise-linear through dark blue, purple, red, orange, pale yellow.
  static const float stops[5][3] = {{0.0f, 0.0f, 0.1f},
                                    {0.35f, 0.0f, 0.45f},
                                    {0.85f, 0.1f, 0.15f},
                                    {1.0f, 0.55f, 0.0f},
                                    {1.0f, 1.0f, 0.6f}};
  const double x = t * 4.0;
  const int i = std::min(3, int(x));
  const float f = float(x - i);
  for (int c = 0; c < 3; ++c)
    rgb[c] = srgbDecode(stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f);
}

ImageF errorHeatmap(const ImageF& a, const ImageF& b, bool linear) {
  checkSameSize(a, b);
  const auto pa = planes(a, linear), pb = planes(b, linear);
  std::vector<double> e(pa[0].size());
  double largest = 0;
  for (size_t i = 0; i < e.size(); ++i) {
    for (int c = 0; c < 3; ++c) e[i] += std::abs(pa[c][i] - pb[c][i]) / 3.0;
    largest = std::max(largest, e[i]);
  }
  ImageF out{a.width, a.height, std::vector<float>(e.size() * 4, 1.0f)};
  for (size_t i = 0; i < e.size(); ++i)
    falseColor(largest > 0 ? e[i] / largest : 0.0, &out.rgba[i * 4]);
  return out;
}

}  // namespace dof
