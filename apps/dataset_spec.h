#pragma once
// A dataset spec (dofgraph dataset SPEC.json): scenes, a sweep of the lens over them (a grid,
// or N random draws with a seed), the graph that makes each defocused image and the AOVs
// beside it. Its samples are planned from the spec alone, so every shard of a run agrees on
// them, their values and their names (docs/datasets.md).
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace dof {

struct DatasetScene {
  std::string name;  // folder names start with it
  std::string scene;
  int cameraIndex = 0;
  std::vector<std::string> overrides;  // camera.FIELD=VALUE placing the camera
};

// The swept camera fields, in manifest order.
inline const std::vector<std::string>& sweptFields() {
  static const std::vector<std::string> fields = {"focus_distance_m", "f_number", "focal_length_mm",
                                                  "aperture_blades"};
  return fields;
}

struct DatasetSample {
  int index = 0;               // in the whole dataset
  int scene = 0;               // into DatasetSpec::scenes
  std::vector<double> values;  // one a swept field present (sweptFields order); NaN: not swept
  std::string folder;          // SCENE_00012
  std::vector<std::string> cameraOverrides() const;
};

struct DatasetSpec {
  std::string path;
  std::string name;
  glm::ivec2 size{256, 256};
  std::string graph;                   // resolved; the accumulation graph by default
  std::vector<std::string> overrides;  // the graph's, as --set
  std::vector<std::string> aovs;
  std::vector<DatasetScene> scenes;
  std::vector<DatasetSample> samples;
};

// Reads, checks and plans `path`; a mistake fails naming the file and the field.
DatasetSpec parseDatasetSpec(const std::string& path, const std::string& defaultGraph);

// "I/N" (0 ≤ I < N) → {I, N}; InputError naming --shard.
glm::ivec2 parseShard(const std::string& text);

}  // namespace dof
