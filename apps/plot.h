#pragma once
// A small raster plot for the benchmark: x on a log scale (time, CoC) against y (PSNR, or time
// on a log scale too), one curve per method, labels in stb_easy_font's bitmap font.
#include <string>
#include <vector>

#include "image/image_io.h"

namespace dof {

struct PlotPoint {
  double x;
  double y;
  std::string label;
};

struct PlotCurve {
  std::string name;
  std::vector<PlotPoint> points;  // joined in order of x
};

ImageF plotCurves(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                  const std::vector<PlotCurve>& curves, int width = 900, int height = 600,
                  bool logY = false);

}  // namespace dof
