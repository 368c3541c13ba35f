#include "sim/mujoco_error.h"

#include <mujoco/mujoco.h>

#include <mutex>

namespace mjr {
namespace {

thread_local std::string g_model_file;

std::string Compose(const std::string& file, const std::string& msg, bool warning) {
  std::string out = file.empty() ? std::string("MuJoCo") : file;
  out += warning ? ": MuJoCo warning: " : ": MuJoCo error: ";
  out += msg;
  return out;
}

// MuJoCo is C; the library is built with unwind tables (x86-64 default), so an
// exception thrown from the callback unwinds through its frames to our caller.
void ThrowError(const char* msg) { throw MujocoError(g_model_file, msg ? msg : "", false); }
void ThrowWarning(const char* msg) { throw MujocoError(g_model_file, msg ? msg : "", true); }

}  // namespace

MujocoError::MujocoError(std::string model_file, std::string message, bool is_warning)
    : std::runtime_error(Compose(model_file, message, is_warning)),
      model_file_(std::move(model_file)),
      message_(std::move(message)),
      is_warning_(is_warning) {}

void InstallMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = &ThrowError;
    mju_user_warning = &ThrowWarning;
  });
}

ScopedMujocoModelFile::ScopedMujocoModelFile(std::string model_file)
    : previous_(std::move(g_model_file)) {
  g_model_file = std::move(model_file);
}

ScopedMujocoModelFile::~ScopedMujocoModelFile() { g_model_file = std::move(previous_); }

}  // namespace mjr
