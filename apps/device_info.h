#pragma once
// dofgraph info: the EGL devices this machine lists, each one's GL_RENDERER, and the one a
// render takes.

namespace dof {

int printDeviceInfo();

}  // namespace dof
