#pragma once
// A shot file (shot.schema.json): a frame rate, a length, and keys at times for camera fields,
// interpolated between them (linear, or smooth: a monotone cubic that never overshoots its
// keys), the focus in dioptres as a focus puller's ring turns; a focus found by a ray ("auto",
// a pixel) may follow its target at a limited speed, as a camera's autofocus does.
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lens/lens.h"
#include "scene/scene.h"

namespace dof {

// The camera fields a key may set: numbers, vectors, and `focus` ("auto" or a pixel), which is
// held from its key to the next.
extern const std::vector<std::string> kShotFields;

struct ShotKey {
  double t = 0.0;         // seconds
  nlohmann::json camera;  // some of kShotFields
};

struct Shot {
  std::string path;
  double fps = 24.0;
  int frames = 0;
  bool smooth = true;  // else linear
  // Where set (> 0), a focus found by a ray moves toward its target at most this fast.
  double focusSpeedDioptresPerS = 0.0;
  std::vector<ShotKey> keys;

  double timeOf(int frame) const { return double(frame) / fps; }
};

// Reads and checks a shot file: one InputError naming the file, the key's index and the field.
Shot parseShotFile(const std::string& path);
Shot parseShotText(const std::string& text, const std::string& path);

// The camera block fields of time `t`: each field interpolated between the keys that set it
// (held before the first and after the last), focus_distance_m in dioptres.
nlohmann::json shotFieldsAt(const Shot& shot, double t);

// The cameras of every frame up to `last` (inclusive), each `block` (the graph's camera block)
// with the shot's fields of its time on top, resolved against `scene` at `size`. Where the
// focus is found by a ray and the shot limits its speed, frame by frame the focus moves toward
// what the ray meets by at most the speed over one frame, in dioptres, from the first frame's.
std::vector<Camera> shotCameras(const Shot& shot, const nlohmann::json& block, const Scene& scene,
                                glm::ivec2 size, int last);

// A monotone cubic through (t_i, y_i) (Fritsch–Carlson tangents: flat at a turning key, so it
// never passes a key's value between two keys), or the polyline where !smooth; held outside.
double interpolateTrack(const std::vector<double>& t, const std::vector<double>& y, double at,
                        bool smooth);

}  // namespace dof
