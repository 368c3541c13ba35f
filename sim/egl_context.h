#pragma once
// Off-screen OpenGL through EGL, with no display and no window.

#include <memory>
#include <stdexcept>
#include <string>

namespace mjr {

/// No EGL path produced a usable OpenGL context. what() lists every path tried.
class EglUnavailableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An EGL display + compatibility-profile OpenGL context, current on the creating thread.
/// Tries, in order: a hardware GPU through EGL_EXT_platform_device (NVIDIA and other
/// vendors), Mesa's surfaceless platform (llvmpipe on machines with no GPU), Mesa's
/// software EGL device, and finally EGL_DEFAULT_DISPLAY. Non-copyable, non-movable.
class EglContext {
 public:
  /// Creates and makes current. Throws EglUnavailableError with what was tried and what to
  /// install or set when no path works.
  static std::unique_ptr<EglContext> Create();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes the context current on the calling thread.
  void MakeCurrent() const;

  /// Which path succeeded and the GL renderer string, e.g.
  /// "surfaceless: llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& description() const { return description_; }

 private:
  EglContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string description_;
};

}  // namespace mjr
