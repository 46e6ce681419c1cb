#include "plot.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>

#include "image/metrics.h"

namespace dof {
namespace {

class Canvas {
 public:
  Canvas(int w, int h) : image_{w, h, std::vector<float>(size_t(w) * h * 4, 1.0f)} {}

  void pixel(int x, int y, const float* c) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
    std::copy_n(c, 3, image_.at(x, y));
  }
  void rect(int x0, int y0, int x1, int y1, const float* c) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) pixel(x, y, c);
  }
  void line(double x0, double y0, double x1, double y1, const float* c, int thick = 1) {
    const int steps = int(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps;
      const int x = int(std::lround(x0 + (x1 - x0) * t)), y = int(std::lround(y0 + (y1 - y0) * t));
      rect(x - thick / 2, y - thick / 2, x + thick / 2, y + thick / 2, c);
    }
  }
  // Text at (x, y) top-left, scaled; stb_easy_font gives quads of 4 vertices, 16 bytes each.
  void text(double x, double y, const std::string& s, const float* c, int scale = 2) {
    static char buffer[99999];
    const int quads =
        stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, buffer, sizeof(buffer));
    for (int q = 0; q < quads; ++q) {
      const float* v = reinterpret_cast<const float*>(buffer + q * 64);
      const int qx0 = int(x + v[0] * scale), qy0 = int(y + v[1] * scale);
      const int qx1 = int(x + v[8] * scale) - 1, qy1 = int(y + v[9] * scale) - 1;
      rect(qx0, qy0, qx1, qy1, c);
    }
  }
  static int textWidth(const std::string& s, int scale = 2) {
    return stb_easy_font_width(const_cast<char*>(s.c_str())) * scale;
  }
  ImageF& image() { return image_; }

 private:
  ImageF image_;
};

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, v >= 100 ? "%.0f" : v >= 10 ? "%.1f" : "%.2g", v);
  return b;
}

}  // namespace

ImageF plotCurves(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                  const std::vector<PlotCurve>& curves, int width, int height, bool logY) {
  Canvas canvas(width, height);
  const float black[3] = {0, 0, 0}, grey[3] = {0.8f, 0.8f, 0.8f};
  const int left = 90, right = 230, top = 70, bottom = 70;
  auto ty = [&](double v) { return logY ? std::log10(v) : v; };
  auto plotted = [&](const PlotPoint& p) { return p.x > 0 && std::isfinite(ty(p.y)); };
  double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
  for (const auto& c : curves)
    for (const auto& p : c.points) {
      if (!plotted(p)) continue;
      x0 = std::min(x0, std::log10(p.x));
      x1 = std::max(x1, std::log10(p.x));
      y0 = std::min(y0, ty(p.y));
      y1 = std::max(y1, ty(p.y));
    }
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  x0 = std::floor(x0 * 2) / 2 - 0.1, x1 = std::ceil(x1 * 2) / 2 + 0.1;
  if (logY)
    y0 = std::floor(y0 * 2) / 2 - 0.1, y1 = std::ceil(y1 * 2) / 2 + 0.1;
  else
    y0 = std::floor(y0 / 2) * 2 - 1, y1 = std::ceil(y1 / 2) * 2 + 1;
  const double pw = width - left - right, ph = height - top - bottom;
  auto px = [&](double v) { return left + (std::log10(v) - x0) / (x1 - x0) * pw; };
  auto py = [&](double v) { return top + (1.0 - (ty(v) - y0) / (y1 - y0)) * ph; };

  // Ticks at 1, 2 and 5 a decade on a log axis from lo to hi (in log10).
  auto logTicks = [](double lo, double hi, const std::function<void(double)>& tick) {
    for (double e = std::floor(lo); e <= hi; e += 1)
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, e);
        if (std::log10(v) >= lo && std::log10(v) <= hi) tick(v);
      }
  };
  logTicks(x0, x1, [&](double v) {
    canvas.line(px(v), top, px(v), top + ph, grey);
    canvas.text(px(v) - Canvas::textWidth(fmt(v)) / 2, top + ph + 8, fmt(v), black);
  });
  auto yTick = [&](double v) {
    canvas.line(left, py(v), left + pw, py(v), grey);
    canvas.text(left - 10 - Canvas::textWidth(fmt(v)), py(v) - 7, fmt(v), black);
  };
  if (logY) {
    logTicks(y0, y1, yTick);
  } else {
    const double yStep = (y1 - y0) > 24 ? 5 : 2;
    for (double v = std::ceil(y0 / yStep) * yStep; v <= y1; v += yStep) yTick(v);
  }
  canvas.line(left, top, left, top + ph, black, 2);
  canvas.line(left, top + ph, left + pw, top + ph, black, 2);
  canvas.text(left, 10, title, black, 2);
  canvas.text(left + pw / 2 - Canvas::textWidth(xLabel) / 2, height - 30, xLabel, black);
  canvas.text(10, top - 26, yLabel, black);

  for (size_t i = 0; i < curves.size(); ++i) {
    float color[3];
    falseColor(curves.size() == 1 ? 0.5 : 0.1 + 0.75 * double(i) / (curves.size() - 1), color);
    std::vector<PlotPoint> points;
    std::copy_if(curves[i].points.begin(), curves[i].points.end(), std::back_inserter(points),
                 plotted);
    std::sort(points.begin(), points.end(),
              [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
    for (size_t k = 0; k + 1 < points.size(); ++k)
      canvas.line(px(points[k].x), py(points[k].y), px(points[k + 1].x), py(points[k + 1].y), color,
                  2);
    for (const auto& p : points) {
      canvas.rect(int(px(p.x)) - 3, int(py(p.y)) - 3, int(px(p.x)) + 3, int(py(p.y)) + 3, color);
      canvas.text(px(p.x) + 6, py(p.y) - 14, p.label, black, 1);
    }
    const int ly = top + 10 + int(i) * 22;
    canvas.rect(left + int(pw) + 20, ly, left + int(pw) + 36, ly + 10, color);
    canvas.text(left + pw + 44, ly - 2, curves[i].name, black);
  }
  return std::move(canvas.image());
}

}  // namespace dof
