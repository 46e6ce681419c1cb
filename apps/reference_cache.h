#pragma once
// The bench's references, rendered once and kept in a cache folder: an image is found again by
// what makes it (graph text, scene and its file's time, size, overrides, the reference
// revision) and used while the shaders its render read are as they were. A shader no reference
// reads, such as the one of the DOF method being worked on, keeps every reference.
#include <string>
#include <vector>

#include "gl/context.h"
#include "graph/renderer.h"
#include "image/image_io.h"
#include "scene/shot.h"

namespace dof {

ImageF cachedRender(const RenderRequest& request, const std::string& cacheDir, const GlContext& gl);
// Every frame of a shot (the shot file's text is part of what finds them), rendered with one
// renderer where any frame is missing or a shader it read has changed.
std::vector<ImageF> cachedShotRender(const RenderRequest& request, const Shot& shot,
                                     const std::string& cacheDir, const GlContext& gl);

}  // namespace dof
