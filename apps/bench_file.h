#pragma once
// A bench file (bench/*.json): its scenes, the configurations timed on each and the reference
// they are measured against.
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace dof {

struct BenchScene {
  std::string name;
  std::string scene;
  std::vector<std::string> overrides;
  std::string sweep;  // scenes of one sweep share a plot of frame time against largest CoC
  // A shot file (shot.schema.json): every frame rendered, each against its own reference, and
  // the frames' changes against the reference's (the temporal figure). Empty: one still.
  std::string shot;
  glm::ivec2 size{0};  // where set, this scene's image size instead of the file's
  // Scenes of one resolution sweep share plots of frame time and memory against pixels.
  std::string resolutionSweep;
};

struct BenchConfig {
  std::string method;
  std::string label;
  std::string graph;
  std::vector<std::string> overrides;
  int repeats = 0;  // frames timed; 0: the file's
};

struct BenchFile {
  std::string path;
  std::string name;
  std::string description;
  glm::ivec2 size{512, 512};
  int repeats = 3;
  // A still scene's configurations timed in this many rounds, each round a share of every one's
  // frames in turn: a slow spell of the machine falls on them alike, and the ratios between
  // them hold (one round: each configuration's frames back to back, one renderer at a time).
  int rounds = 1;
  BenchConfig reference;
  std::vector<BenchScene> scenes;
  std::vector<BenchConfig> configs;
};

// Reads and checks `path`; bad input fails with the file and the field named.
BenchFile parseBenchFile(const std::string& path);

}  // namespace dof
