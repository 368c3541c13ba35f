// Fuzz target: a mesh file through assimp and our conversion (scenes/mesh_import.h). The
// first byte picks the format (the file's extension), the rest is the file.

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scenes/mesh_import.h"
#include "scenes/mjcf.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".obj", ".stl", ".ply", ".gltf", ".dae", ".off"};
  const std::string ext = kExtensions[data[0] % 6];
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("mjrescue_fuzz_mesh_" + std::to_string(::getpid()) + ext);
  {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    scenes::MjcfDocument doc;
    scenes::ImportOptions o;
    o.cls = "chair";
    o.id = "fuzz";
    (void)scenes::ImportMesh(doc, file, o);
  } catch (const scenes::MeshImportError& e) {
    fuzz::RequireNamed(e, file.string());
  }
  std::filesystem::remove(file);
  return 0;
}
