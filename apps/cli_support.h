#pragma once
// The smaller subcommands and the parsing helpers of the command line.
#include <CLI/CLI.hpp>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace dof {

// "WxH" → size; throws InputError naming --size.
glm::ivec2 parseSize(const std::string& text);

// dofgraph passes: every type with its parameters and declared slots.
int listPasses(const std::vector<std::string>& pluginPaths);

struct LensOptions {
  std::string graphPath;  // optional: its camera block is the starting point
  std::vector<std::string> overrides;
  std::vector<double> depths;
  int width = 512;
  int height = 0;         // 0: as wide
  std::string scenePath;  // optional: the camera a render of this scene would use
  int cameraIndex = 0;
};
void addLensOptions(CLI::App& cmd, LensOptions& options);
// dofgraph lens: field of view, aperture, hyperfocal distance, DOF limits, CoC per depth.
int printLens(const LensOptions& options);

}  // namespace dof
