#include "scenes/mesh_builder.h"

#include <cmath>
#include <cstdio>

#include "common/png.h"

namespace mjr::scenes {
namespace {

// Fixed-precision number for OBJ text.
void AppendNum(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6f", v);
  std::string s(buf);
  if (s == "-0.000000") s = "0.000000";
  out += s;
}

// Adds triangle (a, b, c), flipped if needed so that its normal points along `outward`.
void Tri(TriMesh& m, int a, int b, int c, const Eigen::Vector3d& outward) {
  const Eigen::Vector3d n =
      (m.positions[b] - m.positions[a]).cross(m.positions[c] - m.positions[a]);
  if (n.dot(outward) >= 0) {
    m.triangles.push_back({a, b, c});
  } else {
    m.triangles.push_back({a, c, b});
  }
}

// Adds the convex quad a, b, c, d (in order around its rim) facing `outward`.
void Quad(TriMesh& m, int a, int b, int c, int d, const Eigen::Vector3d& outward) {
  Tri(m, a, b, c, outward);
  Tri(m, a, c, d, outward);
}

}  // namespace

int TriMesh::Add(const Eigen::Vector3d& p, const Eigen::Vector2d& uv) {
  positions.push_back(p);
  uvs.push_back(uv);
  return static_cast<int>(positions.size()) - 1;
}

void TriMesh::Append(const TriMesh& other) {
  const int base = static_cast<int>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

std::string TriMesh::ToObj() const {
  std::string out = "# mjrescue procedural mesh\n";
  out.reserve(64 * (positions.size() + triangles.size()));
  for (const auto& p : positions) {
    out += "v ";
    AppendNum(out, p.x());
    out += ' ';
    AppendNum(out, p.y());
    out += ' ';
    AppendNum(out, p.z());
    out += '\n';
  }
  for (const auto& t : uvs) {
    out += "vt ";
    AppendNum(out, t.x());
    out += ' ';
    AppendNum(out, t.y());
    out += '\n';
  }
  for (const auto& f : triangles) {
    out += "f";
    for (int i = 0; i < 3; ++i) {
      const std::string k = std::to_string(f[i] + 1);
      out += ' ';
      out += k;
      out += '/';
      out += k;
    }
    out += '\n';
  }
  return out;
}

TriMesh MakeUvEllipsoid(const Eigen::Vector3d& r, int n_az, int n_el) {
  TriMesh m;
  // Rows from the top pole (v = 1) to the bottom pole (v = 0); columns from azimuth -pi.
  for (int j = 0; j <= n_el; ++j) {
    const double el = M_PI / 2 - M_PI * j / n_el;
    for (int i = 0; i <= n_az; ++i) {
      const double az = -M_PI + 2 * M_PI * i / n_az;
      const Eigen::Vector3d p(r.x() * std::cos(el) * std::cos(az),
                              r.y() * std::cos(el) * std::sin(az), r.z() * std::sin(el));
      m.Add(p, {static_cast<double>(i) / n_az, 1.0 - static_cast<double>(j) / n_el});
    }
  }
  const int row = n_az + 1;
  for (int j = 0; j < n_el; ++j) {
    for (int i = 0; i < n_az; ++i) {
      const int a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      // Seen from outside, azimuth grows to the right and rows go down: a b on top,
      // d c below; counter-clockwise is a, d, c, b.
      if (j != 0) m.triangles.push_back({a, d, b});
      if (j != n_el - 1) m.triangles.push_back({b, d, c});
    }
  }
  return m;
}

TriMesh MakeTexturedPlate(double w, double h, double t) {
  TriMesh m;
  const double x0 = -t / 2, x1 = t / 2, y0 = -w / 2, y1 = w / 2, z0 = -h / 2, z1 = h / 2;
  // Front (+x): seen from +x, image right is +y.
  Quad(m, m.Add({x1, y0, z0}, {0, 0}), m.Add({x1, y1, z0}, {1, 0}), m.Add({x1, y1, z1}, {1, 1}),
       m.Add({x1, y0, z1}, {0, 1}), Eigen::Vector3d::UnitX());
  // The other five faces sample the texture's corner.
  const Eigen::Vector2d e(0.002, 0.002);
  auto face = [&](Eigen::Vector3d p0, Eigen::Vector3d p1, Eigen::Vector3d p2, Eigen::Vector3d p3,
                  Eigen::Vector3d n) {
    Quad(m, m.Add(p0, e), m.Add(p1, e), m.Add(p2, e), m.Add(p3, e), n);
  };
  face({x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}, -Eigen::Vector3d::UnitX());
  face({x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}, Eigen::Vector3d::UnitY());
  face({x1, y0, z0}, {x0, y0, z0}, {x0, y0, z1}, {x1, y0, z1}, -Eigen::Vector3d::UnitY());
  face({x0, y0, z1}, {x0, y1, z1}, {x1, y1, z1}, {x1, y0, z1}, Eigen::Vector3d::UnitZ());
  face({x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}, -Eigen::Vector3d::UnitZ());
  return m;
}

TriMesh MakeTexturedDisc(double radius, double t, int n) {
  TriMesh m;
  const double x0 = -t / 2, x1 = t / 2;
  const Eigen::Vector2d e(0.002, 0.002);
  const int cf = m.Add({x1, 0, 0}, {0.5, 0.5});
  const int cb = m.Add({x0, 0, 0}, e);
  std::vector<int> front, back, rim_f, rim_b;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const double y = radius * std::cos(a), z = radius * std::sin(a);
    // Seen from +x, image right is +y and up is +z.
    front.push_back(m.Add({x1, y, z}, {0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a)}));
    back.push_back(m.Add({x0, y, z}, e));
    rim_f.push_back(m.Add({x1, y, z}, e));
    rim_b.push_back(m.Add({x0, y, z}, e));
  }
  for (int i = 0; i < n; ++i) {
    const int k = (i + 1) % n;
    const double a = 2 * M_PI * (i + 0.5) / n;
    Tri(m, cf, front[i], front[k], Eigen::Vector3d::UnitX());
    Tri(m, cb, back[i], back[k], -Eigen::Vector3d::UnitX());
    Quad(m, rim_b[i], rim_b[k], rim_f[k], rim_f[i], Eigen::Vector3d(0, std::cos(a), std::sin(a)));
  }
  return m;
}

std::string AddMesh(MjcfDocument& doc, const std::string& name, const TriMesh& mesh) {
  const std::string file = "assets/" + name + ".obj";
  doc.AddFile(file, mesh.ToObj());
  if (!doc.FindMesh(name)) {
    Mesh m;
    m.name = name;
    m.file = file;
    m.vertices = mesh.positions;
    doc.meshes.push_back(std::move(m));
  }
  return name;
}

std::string AddTexturedMaterial(MjcfDocument& doc, const std::string& name, const cv::Mat& bgr,
                                double specular, double shininess) {
  const std::string file = "assets/" + name + ".png";
  doc.AddFile(file, EncodePng(bgr, 6));
  if (!doc.HasTexture(name)) {
    Texture t;
    t.name = name;
    t.type = "2d";
    t.file = file;
    doc.textures.push_back(std::move(t));
  }
  if (!doc.HasMaterial(name)) {
    Material m;
    m.name = name;
    m.texture = name;
    m.specular = specular;
    m.shininess = shininess;
    doc.materials.push_back(std::move(m));
  }
  return name;
}

}  // namespace mjr::scenes
