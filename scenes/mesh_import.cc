#include "scenes/mesh_import.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "scenes/asset_util.h"
#include "scenes/face_texture.h"
#include "scenes/mesh_builder.h"

namespace mjr::scenes {
namespace {

constexpr int kMaxTexturePx = 512;  // imported textures are downsized to this side

// The rotation taking the file's up axis to +z (and, for y-up files, their forward +z to +x).
Eigen::Matrix3d UpAxisRotation(const std::string& up) {
  Eigen::Matrix3d R;
  if (up == "z")
    R.setIdentity();
  else if (up == "y")
    R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  else if (up == "x")
    R << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  else if (up == "-z")
    R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  else if (up == "-y")
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  else if (up == "-x")
    R << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  else
    throw std::invalid_argument("ImportMesh: up_axis '" + up +
                                "' is not one of x, y, z, -x, -y, -z");
  return R;
}

// The diffuse texture of a material as a BGR image, or empty when it has none.
cv::Mat DiffuseTexture(const aiScene* scene, const aiMaterial* mat,
                       const std::filesystem::path& file) {
  aiString path;
  bool found = false;
  for (aiTextureType t : {aiTextureType_DIFFUSE, aiTextureType_BASE_COLOR}) {
    if (mat->GetTextureCount(t) > 0 && mat->GetTexture(t, 0, &path) == AI_SUCCESS) {
      found = true;
      break;
    }
  }
  if (!found || path.length == 0) return {};
  const std::string p = path.C_Str();
  cv::Mat img;
  if (const aiTexture* tex = scene->GetEmbeddedTexture(p.c_str())) {
    if (tex->mHeight == 0) {  // compressed (PNG, JPEG) bytes
      const std::vector<uchar> bytes(reinterpret_cast<const uchar*>(tex->pcData),
                                     reinterpret_cast<const uchar*>(tex->pcData) + tex->mWidth);
      img = cv::imdecode(bytes, cv::IMREAD_COLOR);
    } else {  // raw ARGB8888 texels
      img.create(static_cast<int>(tex->mHeight), static_cast<int>(tex->mWidth), CV_8UC3);
      for (unsigned y = 0; y < tex->mHeight; ++y)
        for (unsigned x = 0; x < tex->mWidth; ++x) {
          const aiTexel& t = tex->pcData[y * tex->mWidth + x];
          img.at<cv::Vec3b>(static_cast<int>(y), static_cast<int>(x)) = cv::Vec3b(t.b, t.g, t.r);
        }
    }
    if (img.empty())
      throw MeshImportError(file.string() + ": embedded texture '" + p + "' cannot be decoded");
  } else {
    std::filesystem::path tp = std::filesystem::path(p);
    if (tp.is_relative()) tp = file.parent_path() / tp;
    img = cv::imread(tp.string(), cv::IMREAD_COLOR);
    if (img.empty())
      throw MeshImportError(file.string() + ": texture '" + tp.string() +
                            "' is missing or unreadable");
  }
  const int side = std::max(img.cols, img.rows);
  if (side > kMaxTexturePx) {
    const double f = static_cast<double>(kMaxTexturePx) / side;
    cv::resize(img, img, cv::Size(), f, f, cv::INTER_AREA);
  }
  return img;
}

Eigen::Vector4d DiffuseColour(const aiMaterial* mat) {
  aiColor4D c(0.7f, 0.7f, 0.7f, 1.0f);
  if (mat->Get(AI_MATKEY_BASE_COLOR, c) != AI_SUCCESS) mat->Get(AI_MATKEY_COLOR_DIFFUSE, c);
  return {std::clamp<double>(c.r, 0, 1), std::clamp<double>(c.g, 0, 1),
          std::clamp<double>(c.b, 0, 1), std::clamp<double>(c.a, 0.05, 1)};
}

}  // namespace

Body ImportMesh(MjcfDocument& doc, const std::filesystem::path& file,
                const ImportOptions& options) {
  if (options.cls.empty() || options.cls.find_first_of(":/") != std::string::npos) {
    throw std::invalid_argument("ImportMesh " + file.string() + ": class '" + options.cls +
                                "' is empty or has ':' or '/'");
  }
  if (options.id.empty() || options.id.find_first_of(":/") != std::string::npos) {
    throw std::invalid_argument("ImportMesh " + file.string() + ": id '" + options.id +
                                "' is empty or has ':' or '/'");
  }
  if (!(options.height_m > 0) || !std::isfinite(options.height_m)) {
    throw std::invalid_argument("ImportMesh " + file.string() + ": height_m " +
                                std::to_string(options.height_m) + " must be > 0");
  }
  const Eigen::Matrix3d R = UpAxisRotation(options.up_axis);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw MeshImportError(file.string() + ": no such file");

  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                           aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                           aiProcess_ValidateDataStructure);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->HasMeshes()) {
    const std::string why = importer.GetErrorString();
    throw MeshImportError(file.string() + ": cannot read mesh (" +
                          (why.empty() ? "no meshes" : why) + ")");
  }

  // Gather triangle meshes in the converted frame and their common bounds.
  struct Part {
    std::string name;
    unsigned material = 0;
    TriMesh mesh;
  };
  std::vector<Part> parts;
  Aabb box;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    Part p;
    p.name = m->mName.length ? m->mName.C_Str() : "mesh";
    p.material = m->mMaterialIndex;
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const Eigen::Vector3d x =
          R * Eigen::Vector3d(m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z);
      const Eigen::Vector2d uv = m->HasTextureCoords(0) ? Eigen::Vector2d(m->mTextureCoords[0][v].x,
                                                                          m->mTextureCoords[0][v].y)
                                                        : Eigen::Vector2d(0, 0);
      p.mesh.Add(x, uv);
      box.Extend(x);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      p.mesh.triangles.push_back({static_cast<int>(face.mIndices[0]),
                                  static_cast<int>(face.mIndices[1]),
                                  static_cast<int>(face.mIndices[2])});
    }
    if (!p.mesh.triangles.empty()) parts.push_back(std::move(p));
  }
  if (parts.empty()) throw MeshImportError(file.string() + ": no triangles");
  const Eigen::Vector3d size = box.size();
  const double height = size.z() > 1e-9 ? size.z() : size.maxCoeff();
  if (!(height > 1e-9)) throw MeshImportError(file.string() + ": mesh has zero extent");
  const double scale = options.height_m / height;
  const Eigen::Vector3d origin(box.centre().x(), box.centre().y(), box.lo.z());

  const std::string name = options.cls + ":" + options.id;
  const std::string prefix = internal::AssetPrefix(options.cls, options.id);
  Body body;
  body.name = name;
  std::map<unsigned, std::string> materials;  // source material -> our material
  std::map<unsigned, Eigen::Vector4d> colours;
  for (size_t i = 0; i < parts.size(); ++i) {
    Part& p = parts[i];
    for (auto& x : p.mesh.positions) x = (x - origin) * scale;
    const std::string mesh_name = AddMesh(doc, prefix + "_m" + std::to_string(i), p.mesh);
    Geom g;
    std::string part_name = p.name;
    for (char& c : part_name) {
      if (c == '/' || c == ':' || c == '"' || c == '<' || c == '>' || c == '&' || c == ' ') c = '_';
    }
    g.name = name + "/" + std::to_string(i) + "/" + part_name;
    g.type = "mesh";
    g.mesh = mesh_name;
    // Material: the diffuse texture as PNG, or the diffuse colour.
    if (!materials.count(p.material) && !colours.count(p.material)) {
      const aiMaterial* mat =
          p.material < scene->mNumMaterials ? scene->mMaterials[p.material] : nullptr;
      cv::Mat tex = mat ? DiffuseTexture(scene, mat, file) : cv::Mat();
      if (!tex.empty()) {
        materials[p.material] =
            AddTexturedMaterial(doc, prefix + "_tex" + std::to_string(p.material), tex, 0.2, 0.2);
      } else {
        colours[p.material] = mat ? DiffuseColour(mat) : Eigen::Vector4d(0.7, 0.7, 0.7, 1);
      }
    }
    if (materials.count(p.material)) {
      g.material = materials[p.material];
    } else {
      g.material = internal::Finish(doc, "matte");
      g.rgba = colours[p.material];
    }
    body.geoms.push_back(g);
  }
  return body;
}

}  // namespace mjr::scenes
