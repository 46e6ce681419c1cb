#include "resource_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/text.h"
#include "image/metrics.h"
#include "lens/lens_uniforms.h"

namespace dof::viewer {
namespace {

bool singleChannel(Format f) {
  return f == Format::R16F || f == Format::R32F || f == Format::Depth32F || f == Format::R32UI ||
         f == Format::RG16F || f == Format::RG32F;
}

bool meansNothing(float v, Format f) {
  if (!std::isfinite(v)) return true;
  switch (f) {
    case Format::Depth32F:
      return v == 0.0f;  // reversed Z: the far plane, where nothing was drawn
    case Format::R32UI:
      return v >= 4294967040.0f;  // 0xFFFFFFFF, the end of a list, as a float
    default:
      return v >= kSkyDepth;
  }
}

TextureDisplay falseColour(const ImageF& values, Format format) {
  TextureDisplay d{values, "", std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()};
  const size_t n = values.rgba.size() / 4;
  size_t nothing = 0;
  for (size_t i = 0; i < n; ++i) {
    const float v = values.rgba[i * 4];
    if (meansNothing(v, format)) {
      ++nothing;
      continue;
    }
    d.low = std::min(d.low, double(v));
    d.high = std::max(d.high, double(v));
  }
  if (nothing == n) d.low = d.high = 0.0;
  const double span = d.high - d.low;
  for (size_t i = 0; i < n; ++i) {
    float* px = &d.image.rgba[i * 4];
    if (meansNothing(px[0], format)) {
      px[0] = px[1] = px[2] = 0.2f;
    } else {
      falseColor(span > 0.0 ? (px[0] - d.low) / span : 0.5, px);
    }
    px[3] = 1.0f;
  }
  d.legend = std::string(formatName(format)) + ", false colour " + formatNumber(d.low) + " .. " +
             formatNumber(d.high) + (nothing ? ", grey: nothing there" : "");
  return d;
}

}  // namespace

std::vector<ViewableTexture> viewableTextures(const CompiledGraph& graph) {
  std::vector<ViewableTexture> views;
  auto add = [&](int r, bool output) {
    for (const auto& v : views)
      if (v.resource == r) return;
    const VirtualResource& res = graph.resources[r];
    if (res.decl.kind != ResourceKind::Texture2D) return;
    views.push_back({r, res.name(graph.passes), res.decl.allocationFormat(), output,
                     res.decl.dir == SlotDir::Internal, res.decl.textureSize.relative()});
  };
  for (size_t i = 0; i < graph.file.outputs.size(); ++i) add(graph.outputResource(i), true);
  for (const SlotDir dir : {SlotDir::Output, SlotDir::Internal})
    for (int p : graph.order)
      for (size_t s = 0; s < graph.passes[p].slots.size(); ++s)
        if (graph.passes[p].slots[s].dir == dir) add(graph.slotResource[p][s], false);
  return views;
}

TextureDisplay displayTexture(const ImageF& values, Format format, bool output) {
  if (singleChannel(format)) return falseColour(values, format);
  TextureDisplay d{values, std::string(formatName(format)), 0.0, 0.0};
  if (output) return d;
  float largest = 0.0f;
  for (size_t i = 0; i < d.image.rgba.size(); ++i)
    if (i % 4 != 3 && std::isfinite(d.image.rgba[i])) largest = std::max(largest, d.image.rgba[i]);
  const float scale = largest > 0.0f ? 1.0f / largest : 1.0f;
  for (size_t i = 0; i < d.image.rgba.size(); ++i)
    d.image.rgba[i] = i % 4 == 3 ? 1.0f : d.image.rgba[i] * scale;
  d.high = largest;
  d.legend += ", colour scaled by 1/" + formatNumber(largest);
  return d;
}

}  // namespace dof::viewer
