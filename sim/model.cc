#include "sim/model.h"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/mujoco_error.h"

namespace mjr {
namespace {

std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// mj_loadXML with the error buffer turned into a ModelLoadError.
MjModelPtr LoadWithVfs(const std::string& filename, const mjVFS* vfs, const std::string& shown) {
  InstallMujocoErrorHandlers();
  ScopedMujocoModelFile scope(shown);
  std::array<char, 1024> error{};
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(filename.c_str(), vfs, error.data(), static_cast<int>(error.size()));
  } catch (const MujocoError& e) {
    throw ModelLoadError(shown + ": " + OneLine(e.message()));
  }
  if (!m) {
    std::string reason = OneLine(error.data());
    if (reason.empty()) reason = "MuJoCo could not load the model";
    throw ModelLoadError(shown + ": " + reason);
  }
  return MjModelPtr(m);
}

// An owned mjVFS.
class Vfs {
 public:
  Vfs() : vfs_(std::make_unique<mjVFS>()) { mj_defaultVFS(vfs_.get()); }
  ~Vfs() { mj_deleteVFS(vfs_.get()); }
  Vfs(const Vfs&) = delete;
  Vfs& operator=(const Vfs&) = delete;

  // Adds a file; throws ModelLoadError naming `model` when MuJoCo refuses it.
  void Add(const std::string& file, std::string_view bytes, std::string_view model) {
    if (mj_makeEmptyFileVFS(vfs_.get(), file.c_str(), static_cast<int>(bytes.size())) != 0) {
      throw ModelLoadError(std::string(model) + ": cannot stage '" + file + "' in MuJoCo's VFS (" +
                           std::to_string(vfs_->nfile) + " of " + std::to_string(mjMAXVFS) +
                           " files used)");
    }
    const int idx = mj_findFileVFS(vfs_.get(), file.c_str());
    if (!bytes.empty()) std::memcpy(vfs_->filedata[idx], bytes.data(), bytes.size());
  }
  const mjVFS* get() const { return vfs_.get(); }

 private:
  std::unique_ptr<mjVFS> vfs_;
};

}  // namespace

MjModelPtr LoadModelFromFile(const std::filesystem::path& file) {
  const std::string shown = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    throw ModelLoadError(shown + ": no such file");
  }
  if (std::filesystem::is_directory(file, ec)) {
    throw ModelLoadError(shown + ": is a directory, not a model file");
  }
  std::ifstream probe(file, std::ios::binary);
  if (!probe) throw ModelLoadError(shown + ": cannot be opened for reading");
  return LoadWithVfs(shown, nullptr, shown);
}

MjModelPtr LoadModelFromString(std::string_view xml, std::string_view name,
                               const std::filesystem::path& asset_dir) {
  // MuJoCo 2.2.2 loads XML only from files or a VFS; a VFS file named like a path inside
  // asset_dir makes relative asset paths resolve there (on disk: they are not in the VFS).
  const std::filesystem::path dir = asset_dir.empty() ? std::filesystem::current_path() : asset_dir;
  const std::string vname = (dir / "__mjrescue_inline__.xml").string();
  Vfs vfs;
  vfs.Add(vname, xml, name);
  return LoadWithVfs(vname, vfs.get(), std::string(name));
}

MjModelPtr LoadModelFromMemory(std::string_view xml,
                               const std::map<std::string, std::string>& files,
                               std::string_view name) {
  const std::string vname = "__mjrescue_model__.xml";
  Vfs vfs;
  vfs.Add(vname, xml, name);
  std::map<std::string, std::string> by_name;  // VFS name -> path given
  for (const auto& [path, bytes] : files) {
    const std::string key = std::filesystem::path(path).filename().string();
    const auto [it, fresh] = by_name.emplace(key, path);
    if (!fresh) {
      throw ModelLoadError(std::string(name) + ": files '" + it->second + "' and '" + path +
                           "' share the name '" + key + "', which MuJoCo's VFS cannot tell apart");
    }
    vfs.Add(path, bytes, name);
  }
  return LoadWithVfs(vname, vfs.get(), std::string(name));
}

MjDataPtr MakeData(const mjModel* m) {
  InstallMujocoErrorHandlers();
  MjDataPtr d(mj_makeData(m));
  if (!d) throw MujocoError("", "mj_makeData failed", false);
  mj_forward(m, d.get());
  return d;
}

Simulation LoadSimulation(const std::filesystem::path& file) {
  Simulation s;
  s.source = file.string();
  s.model = LoadModelFromFile(file);
  ScopedMujocoModelFile scope(s.source);
  s.data = MakeData(s.model.get());
  return s;
}

}  // namespace mjr
