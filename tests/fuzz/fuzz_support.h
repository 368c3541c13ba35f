#pragma once
// What the fuzz targets share: the input as text, and the rule that a parser may only fail
// with the project's own errors, which carry a file:line message (docs/hardening.md). Any
// other exception escapes LLVMFuzzerTestOneInput, and libFuzzer reports it as a crash.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

namespace mjr::fuzz {

inline std::string Text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A clean error names the input it is about: aborts (a finding) when `e`'s message does
/// not contain `name`, or is empty.
inline void RequireNamed(const std::exception& e, const std::string& name) {
  const std::string what = e.what();
  if (what.empty() || what.find(name) == std::string::npos) {
    std::fprintf(stderr, "fuzz: an error that does not name %s: %s\n", name.c_str(), what.c_str());
    std::abort();
  }
}

/// A scratch folder for a target that reads files (temp/mjrescue_fuzz_<tag>_<pid>), made
/// at once and removed when the process ends.
struct ScratchDir {
  explicit ScratchDir(const std::string& tag)
      : dir(std::filesystem::temp_directory_path() /
            ("mjrescue_fuzz_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path dir;
};

/// Runs `parse`; an exception of one of `Errors` is a clean error when it names `name`
/// (RequireNamed), and any other exception escapes.
template <typename F>
void ExpectOnly(const std::string& name, F&& parse) {
  (void)name;
  parse();
}
template <typename E, typename... Rest, typename F>
void ExpectOnly(const std::string& name, F&& parse) {
  try {
    ExpectOnly<Rest...>(name, parse);
  } catch (const E& e) {
    RequireNamed(e, name);
  }
}

}  // namespace mjr::fuzz
