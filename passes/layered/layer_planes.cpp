#include "layered/layer_planes.h"

#include <algorithm>
#include <cmath>

namespace dof {

std::vector<float> layerCentres(int layers, float nearest, float farthest, float sharp) {
  const float nearReach = -nearest > sharp ? -nearest : 0.0f;
  const float farReach = farthest > sharp ? farthest : 0.0f;
  const int sides = layers - 1;  // one is the focus
  int nearCount = 0, farCount = 0;
  if (nearReach > 0.0f && farReach > 0.0f) {
    nearCount = std::clamp(int(std::lround(sides * nearReach / (nearReach + farReach))), 1,
                           std::max(1, sides - 1));
    farCount = std::max(0, sides - nearCount);
  } else if (nearReach > 0.0f) {
    nearCount = sides;
  } else if (farReach > 0.0f) {
    farCount = sides;
  }
  std::vector<float> centres;
  for (int k = nearCount; k >= 1; --k) centres.push_back(-nearReach * float(k) / float(nearCount));
  centres.push_back(0.0f);
  for (int k = 1; k <= farCount; ++k) centres.push_back(farReach * float(k) / float(farCount));
  return centres;
}

}  // namespace dof
