#pragma once
// The bench's references, rendered once and kept in a cache folder: an image is found again by
// what makes it (graph text, scene and its file's time, size, overrides, the reference
// revision) and used while the shaders its render read are as they were. A shader no reference
// reads, such as the one of the DOF method being worked on, keeps every reference.
#include <string>

#include "gl/context.h"
#include "graph/renderer.h"
#include "image/image_io.h"

namespace dof {

ImageF cachedRender(const RenderRequest& request, const std::string& cacheDir, const GlContext& gl);

}  // namespace dof
