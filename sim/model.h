#pragma once
// RAII handles for MuJoCo's model and data, and model loading that throws on error.

#include <mujoco/mujoco.h>

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mjr {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// Bad model input: missing file, malformed XML, a model MuJoCo rejects.
/// what() is one line: "<file>: <reason>".
class ModelLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads an MJCF (or MJB) file. Throws ModelLoadError naming the file and MuJoCo's reason.
MjModelPtr LoadModelFromFile(const std::filesystem::path& file);

/// Loads MJCF held in memory; `name` is used in error messages. Assets referenced by
/// relative path are resolved against `asset_dir` (the current directory when empty).
MjModelPtr LoadModelFromString(std::string_view xml, std::string_view name = "<string>",
                               const std::filesystem::path& asset_dir = {});

/// Loads MJCF held in memory with the files it references (path as written in the MJCF ->
/// bytes) through MuJoCo's virtual file system: nothing touches the disk. MuJoCo 2.2.2 keys
/// VFS files by their name without folders, so two files of one name in different folders
/// throw ModelLoadError naming both. `name` is used in error messages.
MjModelPtr LoadModelFromMemory(std::string_view xml,
                               const std::map<std::string, std::string>& files,
                               std::string_view name);

/// Makes mjData for `m` and runs mj_forward so positions are valid. Throws MujocoError.
MjDataPtr MakeData(const mjModel* m);

/// A loaded model with its data, kept together with the file it came from.
struct Simulation {
  std::string source;  ///< file path, or the name given to LoadModelFromString
  MjModelPtr model;
  MjDataPtr data;
};

/// LoadModelFromFile followed by MakeData.
Simulation LoadSimulation(const std::filesystem::path& file);

}  // namespace mjr
