#include "sim/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstring>
#include <functional>
#include <sstream>
#include <vector>

namespace mjr {
namespace {

std::string EglErrorName(EGLint e) {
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
    default: {
      std::ostringstream os;
      os << "0x" << std::hex << e;
      return os.str();
    }
  }
}

bool HasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

struct Attempt {
  std::string name;
  std::function<EGLDisplay()> get_display;
};

// Initialises `dpy` and creates a current compatibility-profile context; returns an error
// text, or "" on success.
std::string TryDisplay(EGLDisplay dpy, EGLContext* out_ctx) {
  if (dpy == EGL_NO_DISPLAY) return "no display (" + EglErrorName(eglGetError()) + ")";
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) {
    return "eglInitialize failed (" + EglErrorName(eglGetError()) + ")";
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(dpy);
    return "desktop OpenGL API not available (" + EglErrorName(eglGetError()) + ")";
  }
  // MuJoCo renders into its own framebuffer object, so any config with depth will do.
  const EGLint with_pbuffer[] = {EGL_SURFACE_TYPE,
                                 EGL_PBUFFER_BIT,
                                 EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_BIT,
                                 EGL_RED_SIZE,
                                 8,
                                 EGL_GREEN_SIZE,
                                 8,
                                 EGL_BLUE_SIZE,
                                 8,
                                 EGL_DEPTH_SIZE,
                                 24,
                                 EGL_NONE};
  const EGLint any_surface[] = {EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_RENDERABLE_TYPE,
                                EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, with_pbuffer, &config, 1, &count) || count < 1) {
    if (!eglChooseConfig(dpy, any_surface, &config, 1, &count) || count < 1) {
      eglTerminate(dpy);
      return "no OpenGL-capable EGL config";
    }
  }
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  if (ctx == EGL_NO_CONTEXT) {
    const std::string err = EglErrorName(eglGetError());
    eglTerminate(dpy);
    return "eglCreateContext failed (" + err + ")";
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    const std::string err = EglErrorName(eglGetError());
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return "eglMakeCurrent without a surface failed (" + err + ")";
  }
  *out_ctx = ctx;
  return "";
}

std::vector<Attempt> Attempts() {
  std::vector<Attempt> out;
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));

  // Devices: hardware first, Mesa's software device later.
  std::vector<EGLDeviceEXT> hardware, software;
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (get_platform_display && query_devices && query_device_string &&
      HasExtension(client_ext, "EGL_EXT_platform_device")) {
    EGLint n = 0;
    if (query_devices(0, nullptr, &n) && n > 0) {
      std::vector<EGLDeviceEXT> devices(n);
      query_devices(n, devices.data(), &n);
      for (EGLint i = 0; i < n; ++i) {
        const char* ext = query_device_string(devices[i], EGL_EXTENSIONS);
        (HasExtension(ext, "EGL_MESA_device_software") ? software : hardware).push_back(devices[i]);
      }
    }
  }
  for (size_t i = 0; i < hardware.size(); ++i) {
    EGLDeviceEXT dev = hardware[i];
    out.push_back({"EGL device " + std::to_string(i) + " (GPU)",
                   [=] { return get_platform_display(EGL_PLATFORM_DEVICE_EXT, dev, nullptr); }});
  }
  if (get_platform_display && HasExtension(client_ext, "EGL_MESA_platform_surfaceless")) {
    out.push_back({"surfaceless (Mesa)", [=] {
                     return get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                                 nullptr);
                   }});
  } else {
    out.push_back({"surfaceless (Mesa)", [] { return EGL_NO_DISPLAY; }});
  }
  for (size_t i = 0; i < software.size(); ++i) {
    EGLDeviceEXT dev = software[i];
    out.push_back({"EGL software device",
                   [=] { return get_platform_display(EGL_PLATFORM_DEVICE_EXT, dev, nullptr); }});
  }
  out.push_back({"EGL_DEFAULT_DISPLAY", [] { return eglGetDisplay(EGL_DEFAULT_DISPLAY); }});
  return out;
}

}  // namespace

std::unique_ptr<EglContext> EglContext::Create() {
  std::ostringstream tried;
  for (const Attempt& a : Attempts()) {
    EGLDisplay dpy = a.get_display();
    EGLContext ctx = EGL_NO_CONTEXT;
    const std::string err = TryDisplay(dpy, &ctx);
    if (err.empty()) {
      std::unique_ptr<EglContext> c(new EglContext());
      c->display_ = dpy;
      c->context_ = ctx;
      const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      c->description_ = a.name + ": " + (renderer ? renderer : "unknown renderer");
      return c;
    }
    tried << (tried.tellp() > 0 ? "; " : "") << a.name << ": " << err;
  }
  throw EglUnavailableError(
      "no off-screen OpenGL context could be created (tried " + tried.str() +
      "). Install Mesa's EGL and GL drivers (apt-get install libegl-mesa0 libgl1-mesa-dri) "
      "or an NVIDIA driver with EGL; or set EGL_PLATFORM=surfaceless");
}

EglContext::~EglContext() {
  auto dpy = static_cast<EGLDisplay>(display_);
  if (dpy != EGL_NO_DISPLAY) {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(dpy, static_cast<EGLContext>(context_));
    eglTerminate(dpy);
  }
}

void EglContext::MakeCurrent() const {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_))) {
    throw EglUnavailableError("eglMakeCurrent failed (" + EglErrorName(eglGetError()) + ")");
  }
}

}  // namespace mjr
