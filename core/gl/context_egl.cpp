#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/error.h"
#include "gl/context.h"
#include "gl/egl_devices.h"

namespace dof {
namespace {

void GLAPIENTRY logDebugMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                                const GLchar* message, const void* verbose) {
  const bool important = severity == GL_DEBUG_SEVERITY_HIGH || type == GL_DEBUG_TYPE_ERROR;
  if (!important && !verbose) return;
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION && !verbose) return;
  std::cerr << "[gl] " << message << "\n";
}

class EglContext : public GlContext {
 public:
  // The device asked for, or else a GPU's before a software one, and Mesa's surfaceless
  // platform last (where EGL enumerates no device).
  EglContext(bool verbose, std::optional<int> device) {
    const std::vector<EglDeviceInfo> devices = listEglDevices();
    if (device) {
      if (*device >= int(devices.size()))
        throw InputError("EGL device " + std::to_string(*device) + ": this machine's EGL lists " +
                         std::to_string(devices.size()) + " (dofgraph info names them)");
      if (!tryDisplay(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT,
                                               devices[size_t(*device)].handle, nullptr)))
        throw std::runtime_error("EGL device " + std::to_string(*device) +
                                 " gave no OpenGL 4.5 core context: " + lastError_);
      onCurrent(verbose, *device);
      return;
    }
    std::string attempts;
    for (int i : preferredDeviceOrder(devices)) {
      if (tryDisplay(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[size_t(i)].handle,
                                              nullptr))) {
        onCurrent(verbose, i);
        return;
      }
      attempts += " device " + std::to_string(i) + ": " + lastError_ + ";";
    }
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (eglExtensionListed(clientExts, "EGL_MESA_platform_surfaceless")) {
      if (tryDisplay(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                              nullptr))) {
        onCurrent(verbose, -1);
        return;
      }
      attempts += " surfaceless: " + lastError_ + ";";
    }
    throw std::runtime_error("no EGL platform gave an OpenGL 4.5 core context:" + attempts);
  }

  void makeCurrent() const override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  }
  void release() const override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }

  ~EglContext() override {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }

 private:
  bool tryDisplay(EGLDisplay display) {
    if (display == EGL_NO_DISPLAY) return failed("no display");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return failed("eglInitialize failed");
    if (!eglBindAPI(EGL_OPENGL_API)) return terminate(display, "no desktop OpenGL API");
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    const bool noConfig =
        eglExtensionListed(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
    if (!noConfig &&
        (!eglChooseConfig(display, configAttribs, &config, 1, &configs) || configs < 1))
      return terminate(display, "no OpenGL config");
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     4,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG,
                                     EGL_TRUE,
                                     EGL_NONE};
    EGLContext context = eglCreateContext(display, noConfig ? EGL_NO_CONFIG_KHR : config,
                                          EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) return terminate(display, "no 4.5 core context");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      eglDestroyContext(display, context);
      return terminate(display, "cannot make a surfaceless context current");
    }
    display_ = display;
    context_ = context;
    return true;
  }

  bool failed(const std::string& why) {
    lastError_ = why;
    return false;
  }
  bool terminate(EGLDisplay display, const std::string& why) {
    eglTerminate(display);
    return failed(why);
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string lastError_;
};

}  // namespace

namespace {

bool glExtensionListed(const char* name) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i)
    if (std::strcmp(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i))), name) ==
        0)
      return true;
  return false;
}

// Both report KiB: NVIDIA's what is available now, AMD's the texture pool's free total.
size_t freeVideoMemoryBytes() {
  constexpr GLenum kNvxAvailable = 0x9049;    // GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX
  constexpr GLenum kAtiTextureFree = 0x87FC;  // TEXTURE_FREE_MEMORY_ATI
  GLint kib[4] = {0, 0, 0, 0};
  if (glExtensionListed("GL_NVX_gpu_memory_info"))
    glGetIntegerv(kNvxAvailable, kib);
  else if (glExtensionListed("GL_ATI_meminfo"))
    glGetIntegerv(kAtiTextureFree, kib);
  return size_t(std::max(kib[0], 0)) * 1024;
}

}  // namespace

void GlContext::onCurrent(bool verbose, int eglDevice) {
  info_.eglDevice = eglDevice;
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "");
  };
  info_.renderer = str(GL_RENDERER);
  info_.version = str(GL_VERSION);
  info_.vendor = str(GL_VENDOR);
  info_.software = info_.renderer.find("llvmpipe") != std::string::npos ||
                   info_.renderer.find("softpipe") != std::string::npos;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info_.maxTextureSize);
  info_.freeMemoryBytes = freeVideoMemoryBytes();
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(logDebugMessage, verbose ? this : nullptr);
  // Reversed-Z with float depth everywhere: depth 1 at the near plane, 0 far away.
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  if (verbose)
    std::cerr << "GL_RENDERER: " << info_.renderer << "\nGL_VERSION: " << info_.version << "\n";
}

std::unique_ptr<GlContext> createHeadlessContext(bool verbose, std::optional<int> device) {
  return std::make_unique<EglContext>(verbose, device ? device : deviceFromEnvironment());
}

}  // namespace dof
