#include "test_scenes.h"

namespace dof::test {

Scene quadScene(const std::vector<TestQuad>& quads) {
  Scene s;
  s.name = "test:quads";
  for (const auto& q : quads) {
    Material m;
    m.baseColor = glm::vec4(q.color, 1.0f);
    m.unlit = true;
    s.materials.push_back(m);
    const uint32_t base = static_cast<uint32_t>(s.vertices.size());
    const glm::vec2 corners[4] = {q.min, {q.max.x, q.min.y}, q.max, {q.min.x, q.max.y}};
    for (const auto& c : corners)
      s.vertices.push_back({{c.x, c.y, q.z}, {0, 0, 1}, {0, 0}, {1, 0, 0, 1}});
    const uint32_t first = static_cast<uint32_t>(s.indices.size());
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(base + i);
    s.draws.push_back({first, 6, static_cast<int>(s.materials.size()) - 1});
  }
  s.computeBounds();
  return s;
}

Camera originCamera(double focalMm, double fNumber, double focusM) {
  Camera c;
  c.position = {0, 0, 0};
  c.target = {0, 0, -1};
  c.focalLengthMm = focalMm;
  c.fNumber = fNumber;
  c.focusDistanceM = focusM;
  c.nearM = 0.1;
  c.farM = 100.0;
  return c;
}

}  // namespace dof::test
