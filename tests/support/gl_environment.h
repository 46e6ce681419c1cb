#pragma once
// One headless GL context for a whole test binary (EGL, as dofgraph render uses).
#include "gl/context.h"

namespace dof::test {

GlContext& gl();

}  // namespace dof::test
