#include "scenes/asset_util.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace mjr::scenes::internal {

std::string Finish(MjcfDocument& doc, const std::string& finish) {
  const std::string name = "mjr_" + finish;
  if (doc.HasMaterial(name)) return name;
  Material m;
  m.name = name;
  if (finish == "cloth") {
    m.specular = 0.05, m.shininess = 0.05;
  } else if (finish == "skin") {
    m.specular = 0.15, m.shininess = 0.2;
  } else if (finish == "plastic") {
    m.specular = 0.5, m.shininess = 0.6;
  } else if (finish == "metal") {
    m.specular = 0.8, m.shininess = 0.8;
  } else if (finish == "glass") {
    m.specular = 0.9, m.shininess = 0.9;
  } else if (finish == "wood") {
    m.specular = 0.2, m.shininess = 0.3;
  } else {
    m.specular = 0.1, m.shininess = 0.1;
  }
  doc.materials.push_back(m);
  return name;
}

Eigen::Vector4d Rgba(double r, double g, double b, double a) { return {r, g, b, a}; }

Eigen::Vector4d Shade(const Eigen::Vector4d& c, double f) {
  return {std::clamp(c[0] * f, 0.0, 1.0), std::clamp(c[1] * f, 0.0, 1.0),
          std::clamp(c[2] * f, 0.0, 1.0), c[3]};
}

Eigen::Vector4d PickColour(Rng& rng, const std::vector<Eigen::Vector3d>& palette, double jitter) {
  const Eigen::Vector3d c = rng.Pick(palette);
  return Shade(Rgba(c.x(), c.y(), c.z()), 1.0 + rng.Uniform(-jitter, jitter));
}

Geom Segment(const std::string& name, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
             const Eigen::Vector4d& rgba, const std::string& material, const std::string& type) {
  Geom g;
  g.name = name;
  g.type = type;
  g.size = {r};
  g.fromto = std::array<double, 6>{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
  g.rgba = rgba;
  g.material = material;
  return g;
}

Geom Prim(const std::string& name, const std::string& type, const std::vector<double>& size,
          const Eigen::Vector3d& pos, const Eigen::Quaterniond& quat, const Eigen::Vector4d& rgba,
          const std::string& material) {
  Geom g;
  g.name = name;
  g.type = type;
  g.size = size;
  g.pos = pos;
  g.quat = quat.normalized();
  g.rgba = rgba;
  g.material = material;
  return g;
}

Eigen::Quaterniond Yaw(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

Eigen::Quaterniond ZTo(const Eigen::Vector3d& dir) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir.normalized());
}

void ShiftContents(Body& body, const Eigen::Vector3d& d) {
  for (Geom& g : body.geoms) {
    if (g.fromto) {
      auto& f = *g.fromto;
      for (int i = 0; i < 3; ++i) {
        f[i] += d[i];
        f[i + 3] += d[i];
      }
    } else {
      g.pos += d;
    }
  }
  for (Site& s : body.sites) s.pos += d;
  for (Camera& c : body.cameras) c.pos += d;
  for (Light& l : body.lights) l.pos += d;
  for (Body& c : body.children) c.pos += d;
}

void GroundAndCentre(Body& body, const MjcfDocument& doc) {
  const Aabb b = body.Bounds(&doc);
  if (b.empty()) return;
  ShiftContents(body, Eigen::Vector3d(-b.centre().x(), -b.centre().y(), -b.lo.z()));
}

std::string AssetPrefix(const std::string& kind, const std::string& id) {
  std::string s = kind + "_" + id;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  }
  return s;
}

double Param(const std::map<std::string, double>& params, const std::string& key, double fallback) {
  const auto it = params.find(key);
  return it == params.end() ? fallback : it->second;
}

}  // namespace mjr::scenes::internal
