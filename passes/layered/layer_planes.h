#pragma once
// Where the layered method cuts the scene: layer centres in signed CoC (CoC is linear in 1/z,
// so equal steps of CoC are equal steps of blur), one exactly at the focus, the rest shared
// between the near and the far side by how far each reaches.
#include <vector>

namespace dof {

// `layers` centres from `nearest` (≤ 0, the frame's most negative CoC) to `farthest` (≥ 0),
// ascending, 0 among them; a side that reaches no further than `sharp` gets none.
std::vector<float> layerCentres(int layers, float nearest, float farthest, float sharp);

}  // namespace dof
