#include "lgp/render/context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "gl.hpp"

namespace lgp::render {
namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error 0x" + std::to_string(e);
  }
}

[[noreturn]] void fail(const std::string& step) {
  throw std::runtime_error("headless OpenGL (EGL) unavailable: " + step + " failed (" +
                           eglErrorName(eglGetError()) + ")");
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// EGL displays are per-process singletons and eglTerminate destroys every context on one, so
// two HeadlessContexts (or available() while one exists) must share a reference count.
std::mutex gDisplayMutex;
std::map<EGLDisplay, int> gDisplayUsers;

void acquireDisplay(EGLDisplay d) {
  std::lock_guard lock(gDisplayMutex);
  ++gDisplayUsers[d];
}

void releaseDisplay(EGLDisplay d) {
  std::lock_guard lock(gDisplayMutex);
  if (--gDisplayUsers[d] == 0) {
    gDisplayUsers.erase(d);
    eglTerminate(d);
  }
}

// Surfaceless first (Mesa, no device enumeration needed), then the first EGL device.
EGLDisplay openDisplay() {
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay)
    throw std::runtime_error(
        "headless OpenGL (EGL) unavailable: no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
  std::string tried;
  if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
    tried += "surfaceless display: " + eglErrorName(eglGetError()) + "; ";
  } else {
    tried += "no EGL_MESA_platform_surfaceless; ";
  }
  if (hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (queryDevices && queryDevices(8, devices, &count) && count > 0) {
      EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
      if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
      tried += "device display: " + eglErrorName(eglGetError());
    } else {
      tried += "no EGL devices";
    }
  } else {
    tried += "no EGL_EXT_platform_device";
  }
  throw std::runtime_error("headless OpenGL (EGL) unavailable: no display (" + tried + ")");
}

}  // namespace

HeadlessContext::HeadlessContext() {
  EGLDisplay display = openDisplay();
  acquireDisplay(display);
  display_ = display;
  try {
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                    EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    // Surfaceless contexts need no surface type; retry without it for drivers that list none.
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count == 0) {
      const EGLint anyAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      if (!eglChooseConfig(display, anyAttribs, &config, 1, &count) || count == 0)
        fail("eglChooseConfig(EGL_OPENGL_BIT)");
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     3,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 3.3 core)");
    context_ = context;
    makeCurrent();
  } catch (...) {
    if (context_) eglDestroyContext(display, context_);
    releaseDisplay(display);
    throw;
  }
}

HeadlessContext::~HeadlessContext() {
  EGLDisplay display = display_;
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context_);
  releaseDisplay(display);
}

void HeadlessContext::makeCurrent() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    fail("eglMakeCurrent(surfaceless)");
}

bool HeadlessContext::available(std::string* why) {
  // Probed once per process; the probe must not steal the caller's current context.
  static const std::string failure = [] {
    const EGLDisplay display = eglGetCurrentDisplay();
    const EGLContext context = eglGetCurrentContext();
    const EGLSurface draw = eglGetCurrentSurface(EGL_DRAW);
    const EGLSurface read = eglGetCurrentSurface(EGL_READ);
    std::string message;
    try {
      HeadlessContext probe;
    } catch (const std::exception& e) {
      message = e.what();
    }
    if (context != EGL_NO_CONTEXT) eglMakeCurrent(display, draw, read, context);
    return message;
  }();
  if (!failure.empty() && why) *why = failure;
  return failure.empty();
}

std::string HeadlessContext::description() const {
  auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

}  // namespace lgp::render
