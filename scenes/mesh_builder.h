#pragma once
// Triangle meshes with texture coordinates, written as OBJ and added to a document.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "scenes/mjcf.h"

namespace mjr::scenes {

/// A triangle mesh whose vertex i has position positions[i] and texture coordinate
/// uvs[i] (one-to-one, as MuJoCo 2.2.2 wants; seams duplicate vertices). Triangles are
/// counter-clockwise seen from outside. Units: metres; uv in [0, 1], v = 0 at the image's
/// bottom (OBJ's convention).
struct TriMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector2d> uvs;
  std::vector<Eigen::Vector3i> triangles;

  /// Appends a vertex and returns its index.
  int Add(const Eigen::Vector3d& p, const Eigen::Vector2d& uv);
  /// Appends the triangles and vertices of `other`.
  void Append(const TriMesh& other);
  /// OBJ text: "v", "vt" and "f a/a b/b c/c" lines, fixed precision (deterministic).
  std::string ToObj() const;
};

/// A UV sphere (ellipsoid with radii r) centred at the origin; texture columns run with
/// azimuth from -180 degrees (u = 0) to 180 degrees (u = 1), so +x is at u = 0.5.
TriMesh MakeUvEllipsoid(const Eigen::Vector3d& r, int n_azimuth, int n_elevation);

/// A flat plate of width_m (y) x height_m (z) x thickness_m (x), centred at the origin,
/// whose +x face shows the whole texture upright (seen from +x); other faces sample the
/// texture's edge.
TriMesh MakeTexturedPlate(double width_m, double height_m, double thickness_m);

/// A disc of radius_m in the y-z plane, thickness_m along x, centred at the origin; its
/// +x face shows the texture's inscribed circle, upright seen from +x.
TriMesh MakeTexturedDisc(double radius_m, double thickness_m, int segments = 32);

/// Adds `mesh` to `doc` as the OBJ file "assets/<name>.obj" and a Mesh asset `name` (with
/// vertices kept for Bounds). Returns `name`.
std::string AddMesh(MjcfDocument& doc, const std::string& name, const TriMesh& mesh);

/// Adds `bgr` as the PNG texture "assets/<name>.png" (type 2d, zlib level 6) and a
/// material `name` using it. Returns `name`.
std::string AddTexturedMaterial(MjcfDocument& doc, const std::string& name, const cv::Mat& bgr,
                                double specular = 0.2, double shininess = 0.2);

}  // namespace mjr::scenes
