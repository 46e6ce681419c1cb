#pragma once
// The EGL devices this machine lists (EGL_EXT_device_enumeration) and the order a headless
// context tries them: a GPU driver's devices before software ones (EGL_MESA_device_software,
// Mesa's llvmpipe), so that a machine with both renders on the GPU, and says which it took.
#include <optional>
#include <string>
#include <vector>

namespace dof {

struct EglDeviceInfo {
  int index = 0;           // in EGL's enumeration: what --device and DOFGRAPH_EGL_DEVICE name
  bool software = false;   // EGL_MESA_device_software
  std::string drmFile;     // the DRM node it drives, where EGL says (EGL_DRM_DEVICE_FILE_EXT)
  void* handle = nullptr;  // the EGLDeviceEXT
};

// Whether a space-separated EGL extension list (eglQueryString's, eglQueryDeviceStringEXT's)
// names `name` whole; false for a null list.
bool eglExtensionListed(const char* list, const char* name);

// Empty where EGL cannot enumerate devices.
std::vector<EglDeviceInfo> listEglDevices();

// The devices' indices, hardware first, then software, each in enumeration order.
std::vector<int> preferredDeviceOrder(const std::vector<EglDeviceInfo>& devices);

// DOFGRAPH_EGL_DEVICE as a device index, none where it is unset or empty; throws InputError
// naming the variable where it is not a non-negative integer.
std::optional<int> deviceFromEnvironment();

}  // namespace dof
