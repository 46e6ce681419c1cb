#pragma once
// The forward pass' parameters, declared apart from the pass that reads them.
#include <vector>

#include "graph/params.h"

namespace dof {

std::vector<ParamDecl> forwardParams();

}  // namespace dof
