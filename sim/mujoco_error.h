#pragma once
// MuJoCo's C error and warning callbacks turned into C++ exceptions.

#include <stdexcept>
#include <string>

namespace mjr {

/// A MuJoCo error or warning, with the model file it concerned when known.
class MujocoError : public std::runtime_error {
 public:
  MujocoError(std::string model_file, std::string message, bool is_warning);
  const std::string& model_file() const { return model_file_; }
  const std::string& message() const { return message_; }
  bool is_warning() const { return is_warning_; }

 private:
  std::string model_file_;
  std::string message_;
  bool is_warning_;
};

/// Installs handlers so that mju_error and mju_warning throw MujocoError. Idempotent,
/// thread-safe; every entry point that calls MuJoCo in this project calls it first.
void InstallMujocoErrorHandlers();

/// While alive, MuJoCo errors on this thread name `model_file` (nests; restores on exit).
class ScopedMujocoModelFile {
 public:
  explicit ScopedMujocoModelFile(std::string model_file);
  ~ScopedMujocoModelFile();
  ScopedMujocoModelFile(const ScopedMujocoModelFile&) = delete;
  ScopedMujocoModelFile& operator=(const ScopedMujocoModelFile&) = delete;

 private:
  std::string previous_;
};

}  // namespace mjr
