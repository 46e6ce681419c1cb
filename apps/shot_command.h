#pragma once
// dofgraph render GRAPH --shot SHOT.json --out DIR/name_%04d.png (or .exr, .pfm), or --out
// shot.mp4 (.webm): every frame of a shot with one compiled graph, one loaded scene and one GL
// context, the camera changed frame to frame; a video encoded by Debian's ffmpeg.
#include <optional>
#include <string>

#include "graph/renderer.h"

namespace dof {

struct ShotOptions {
  std::string shot;
  std::string out;     // a pattern with one %d (%04d...), or a .mp4 / .webm
  std::string frames;  // "A:B", frames A to B − 1; empty: all of them
  std::optional<int> device;
  double maxMemoryMib = 0;  // as render's
};

// The frame range "A:B" (A < B ≤ frames; either side may be left out) → {A, B}.
std::pair<int, int> parseFrameRange(const std::string& text, int frames);

int runShot(const RenderRequest& request, const ShotOptions& options);

}  // namespace dof
