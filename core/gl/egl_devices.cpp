#include "gl/egl_devices.h"

#include <epoxy/egl.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "base/error.h"

namespace dof {

bool eglExtensionListed(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

std::vector<EglDeviceInfo> listEglDevices() {
  if (!eglExtensionListed(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS),
                          "EGL_EXT_device_enumeration"))
    return {};
  EGLint count = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return {};
  std::vector<EGLDeviceEXT> handles(static_cast<size_t>(count));
  eglQueryDevicesEXT(count, handles.data(), &count);
  std::vector<EglDeviceInfo> devices;
  for (EGLint i = 0; i < count; ++i) {
    EglDeviceInfo d;
    d.index = int(i);
    d.handle = handles[size_t(i)];
    const char* extensions = eglQueryDeviceStringEXT(handles[size_t(i)], EGL_EXTENSIONS);
    d.software = eglExtensionListed(extensions, "EGL_MESA_device_software");
    if (eglExtensionListed(extensions, "EGL_EXT_device_drm"))
      if (const char* file = eglQueryDeviceStringEXT(handles[size_t(i)], EGL_DRM_DEVICE_FILE_EXT))
        d.drmFile = file;
    devices.push_back(d);
  }
  return devices;
}

std::vector<int> preferredDeviceOrder(const std::vector<EglDeviceInfo>& devices) {
  std::vector<EglDeviceInfo> sorted = devices;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return !a.software && b.software; });
  std::vector<int> order;
  for (const auto& d : sorted) order.push_back(d.index);
  return order;
}

std::optional<int> deviceFromEnvironment() {
  const char* value = std::getenv("DOFGRAPH_EGL_DEVICE");
  if (!value || !*value) return std::nullopt;
  char* end = nullptr;
  const long n = std::strtol(value, &end, 10);
  if (*end != '\0' || n < 0 || n > 1024)
    throw InputError(std::string("DOFGRAPH_EGL_DEVICE=") + value +
                     ": expected an EGL device's index (dofgraph info lists them)");
  return int(n);
}

}  // namespace dof
