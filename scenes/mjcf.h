#pragma once
// An in-memory MJCF document: assets, a body tree, lights and cameras, written as a
// self-contained scene.xml plus asset files that MuJoCo's own tools load.
//
// Everything is plain data; ToXml() formats numbers with a fixed precision so that the
// same document always gives the same bytes. Labelled bodies follow the "<class>:<id>"
// naming convention of sim/labels.h, named geoms inside them are parts.

#include <Eigen/Geometry>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/model.h"

namespace mjr::scenes {

/// Axis-aligned box; empty when lo > hi.
struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  bool empty() const { return (lo.array() > hi.array()).any(); }
  void Extend(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void Extend(const Aabb& b) {
    if (!b.empty()) {
      Extend(b.lo);
      Extend(b.hi);
    }
  }
  Eigen::Vector3d size() const { return hi - lo; }
  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
  /// True if the boxes overlap by more than `tolerance` metres on every axis.
  bool Intersects(const Aabb& o, double tolerance = 0.0) const;
};

/// A geom. `type` is MJCF's: plane, sphere, capsule, ellipsoid, cylinder, box, mesh.
/// `size` holds MJCF's size values (1-3 used, by type). Either pos/quat or fromto.
struct Geom {
  std::string name;  ///< "" = unnamed; part name inside labelled bodies
  std::string type = "box";
  std::vector<double> size;  ///< MJCF size attribute
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
  std::optional<std::array<double, 6>> fromto;  ///< capsules/cylinders/boxes between points
  std::string material;                         ///< material asset name, or ""
  std::string mesh;                             ///< mesh asset name for type "mesh"
  std::optional<Eigen::Vector4d> rgba;
  int group = 0;                             ///< MuJoCo visibility group (0-2 are shown)
  int contype = 1, conaffinity = 1;          ///< collision bits
  double mass = -1;                          ///< kg; < 0 = MuJoCo's density default
  std::map<std::string, std::string> extra;  ///< further attributes, written verbatim
};

struct Joint {
  std::string name;
  std::string type = "free";  ///< free, hinge, slide, ball
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  std::map<std::string, std::string> extra;
};

struct Camera {
  std::string name;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();  ///< MuJoCo camera: looks along -z
  double fovy_deg = 45;
};

struct Site {
  std::string name;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
  std::vector<double> size{0.01};
  std::string type = "sphere";
  std::optional<Eigen::Vector4d> rgba;
  int group = 3;
};

struct Light {
  std::string name;
  Eigen::Vector3d pos{0, 0, 3};
  Eigen::Vector3d dir{0, 0, -1};
  Eigen::Vector3d diffuse{0.7, 0.7, 0.7};
  Eigen::Vector3d specular{0.3, 0.3, 0.3};
  Eigen::Vector3d ambient{0, 0, 0};
  bool directional = false;
  bool castshadow = false;
  Eigen::Vector3d attenuation{1, 0, 0};
  double cutoff_deg = 45;
};

/// A body and its subtree.
struct Body {
  std::string name;  ///< "<class>:<id>" for labelled instances
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
  bool mocap = false;
  std::vector<Joint> joints;
  std::vector<Geom> geoms;
  std::vector<Camera> cameras;
  std::vector<Site> sites;
  std::vector<Light> lights;
  std::vector<Body> children;

  /// Axis-aligned bounds of the subtree's geoms in this body's parent frame (i.e. with
  /// this body's own pos/quat applied). Planes count by their size; meshes need `doc`.
  Aabb Bounds(const class MjcfDocument* doc = nullptr) const;
  /// Sets pos and a rotation about z (yaw) in radians.
  void Place(const Eigen::Vector3d& p, double yaw_rad);
};

struct Texture {
  std::string name;
  std::string type = "2d";  ///< 2d, cube, skybox
  std::string file;         ///< path relative to the scene folder, or "" for builtin
  std::string builtin;      ///< gradient, checker, flat (when file is empty)
  Eigen::Vector3d rgb1{0.8, 0.8, 0.8}, rgb2{0.2, 0.2, 0.2};
  int width = 256, height = 256;
  std::map<std::string, std::string> extra;
};

struct Material {
  std::string name;
  std::string texture;  ///< "" = none
  Eigen::Vector4d rgba{1, 1, 1, 1};
  Eigen::Vector2d texrepeat{1, 1};
  bool texuniform = false;
  double specular = 0.3, shininess = 0.3, reflectance = 0.0, emission = 0.0;
};

struct Mesh {
  std::string name;
  std::string file;  ///< OBJ/STL path relative to the scene folder
  Eigen::Vector3d scale{1, 1, 1};
  /// Vertex positions in the mesh file's frame (scaled), kept for bounds and placement.
  std::vector<Eigen::Vector3d> vertices;
};

/// A whole model. Files (textures, meshes) are held as bytes until Write().
class MjcfDocument {
 public:
  std::string model_name = "mjrescue";
  double timestep = 0.002;
  int offwidth = 1024, offheight = 768;
  double fovy_deg = 45;
  double znear = 0.01, zfar = 50;  ///< multiples of the model extent, as MuJoCo's <map>
  int shadowsize = 2048;
  Eigen::Vector3d headlight_ambient{0.1, 0.1, 0.1}, headlight_diffuse{0.4, 0.4, 0.4};
  /// Optional fixed model extent (<statistic extent>), so near/far do not depend on size.
  std::optional<double> extent;

  std::vector<Texture> textures;
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  Body worldbody;  ///< its name is ignored; geoms/lights/bodies at world level

  /// Adds a file to be written at `relative_path` under the scene folder. Adding the same
  /// path twice with other bytes throws std::invalid_argument.
  void AddFile(const std::string& relative_path, std::string bytes);
  const std::map<std::string, std::string>& files() const { return files_; }

  bool HasMaterial(const std::string& name) const;
  bool HasTexture(const std::string& name) const;
  const Mesh* FindMesh(const std::string& name) const;

  /// The MJCF text. Deterministic: same document, same bytes.
  std::string ToXml() const;

  /// Writes `dir/scene.xml` and every file, all or nothing (see sim/frame_io.h's
  /// AtomicFileSet). Throws OutputError naming the path.
  void Write(const std::filesystem::path& dir, const std::string& xml_name = "scene.xml") const;

 private:
  std::map<std::string, std::string> files_;
};

/// Loads `doc` into MuJoCo from memory, its files included (sim/model.h
/// LoadModelFromMemory); `name` names it in errors. Throws ModelLoadError.
MjModelPtr LoadDocument(const MjcfDocument& doc, const std::string& name);

/// Formats a number for MJCF: at most 6 decimals, no trailing zeros, "-0" as "0".
std::string Num(double v);

}  // namespace mjr::scenes
