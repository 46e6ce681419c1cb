#include "device_info.h"

#include <exception>
#include <iostream>

#include "gl/context.h"
#include "gl/egl_devices.h"

namespace dof {

int printDeviceInfo() {
  const std::vector<EglDeviceInfo> devices = listEglDevices();
  std::cout << devices.size() << " EGL device" << (devices.size() == 1 ? "" : "s")
            << " (a GPU's tried before a software one; --device N or DOFGRAPH_EGL_DEVICE=N "
               "picks one)\n";
  for (const EglDeviceInfo& d : devices) {
    std::cout << "  device " << d.index << ": " << (d.software ? "software" : "hardware");
    if (!d.drmFile.empty()) std::cout << ", " << d.drmFile;
    try {
      const auto context = createHeadlessContext(false, d.index);
      std::cout << ", GL_RENDERER: " << context->info().renderer << "\n";
    } catch (const std::exception& e) {
      std::cout << ", no OpenGL 4.5 core context (" << e.what() << ")\n";
    }
  }
  const auto taken = createHeadlessContext(false);
  std::cout << "a render takes "
            << (taken->info().eglDevice >= 0 ? "device " + std::to_string(taken->info().eglDevice)
                                             : std::string("Mesa's surfaceless platform"))
            << ": " << taken->info().renderer << "\n";
  return 0;
}

}  // namespace dof
