#include "scenes/mjcf.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/file_io.h"

namespace mjr::scenes {
namespace {

std::string Esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

template <typename V>
std::string Vec(const V& v) {
  std::string o;
  for (int i = 0; i < v.size(); ++i) {
    if (i) o += ' ';  // not " " + Num(): GCC 12 warns falsely (-Wrestrict) on that
    o += Num(v[i]);
  }
  return o;
}

std::string Nums(const std::vector<double>& v) {
  std::string o;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) o += ' ';
    o += Num(v[i]);
  }
  return o;
}

std::string QuatStr(const Eigen::Quaterniond& q) {
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

bool IsIdentity(const Eigen::Quaterniond& q) {
  return std::abs(q.w() - 1.0) < 1e-12 && q.vec().norm() < 1e-12;
}

struct Writer {
  std::ostringstream os;
  void Line(int indent, const std::string& s) { os << std::string(2 * indent, ' ') << s << "\n"; }
};

std::string Attr(const std::string& k, const std::string& v) {
  return " " + k + "=\"" + Esc(v) + "\"";
}

std::string Extra(const std::map<std::string, std::string>& extra) {
  std::string o;
  for (const auto& [k, v] : extra) o += Attr(k, v);
  return o;
}

void WriteGeom(Writer& w, int ind, const Geom& g) {
  std::string s = "<geom";
  if (!g.name.empty()) s += Attr("name", g.name);
  s += Attr("type", g.type);
  if (!g.size.empty()) s += Attr("size", Nums(g.size));
  if (g.fromto) {
    s += Attr("fromto", Vec(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(g.fromto->data())));
  } else {
    if (!g.pos.isZero(0)) s += Attr("pos", Vec(g.pos));
    if (!IsIdentity(g.quat)) s += Attr("quat", QuatStr(g.quat));
  }
  if (!g.mesh.empty()) s += Attr("mesh", g.mesh);
  if (!g.material.empty()) s += Attr("material", g.material);
  if (g.rgba) s += Attr("rgba", Vec(*g.rgba));
  if (g.group != 0) s += Attr("group", std::to_string(g.group));
  if (g.contype != 1) s += Attr("contype", std::to_string(g.contype));
  if (g.conaffinity != 1) s += Attr("conaffinity", std::to_string(g.conaffinity));
  if (g.mass >= 0) s += Attr("mass", Num(g.mass));
  s += Extra(g.extra);
  w.Line(ind, s + "/>");
}

void WriteLight(Writer& w, int ind, const Light& l) {
  std::string s = "<light";
  if (!l.name.empty()) s += Attr("name", l.name);
  s += Attr("pos", Vec(l.pos)) + Attr("dir", Vec(l.dir)) + Attr("diffuse", Vec(l.diffuse)) +
       Attr("specular", Vec(l.specular)) + Attr("ambient", Vec(l.ambient)) +
       Attr("directional", l.directional ? "true" : "false") +
       Attr("castshadow", l.castshadow ? "true" : "false") +
       Attr("attenuation", Vec(l.attenuation)) + Attr("cutoff", Num(l.cutoff_deg));
  w.Line(ind, s + "/>");
}

void WriteBodyContents(Writer& w, int ind, const Body& b) {
  for (const Joint& j : b.joints) {
    if (j.type == "free") {
      w.Line(ind, "<freejoint" + (j.name.empty() ? std::string() : Attr("name", j.name)) + "/>");
      continue;
    }
    std::string s = "<joint";
    if (!j.name.empty()) s += Attr("name", j.name);
    s += Attr("type", j.type) + Attr("axis", Vec(j.axis));
    if (!j.pos.isZero(0)) s += Attr("pos", Vec(j.pos));
    s += Extra(j.extra);
    w.Line(ind, s + "/>");
  }
  for (const Light& l : b.lights) WriteLight(w, ind, l);
  for (const Camera& c : b.cameras) {
    w.Line(ind, "<camera" + Attr("name", c.name) + Attr("pos", Vec(c.pos)) +
                    Attr("quat", QuatStr(c.quat)) + Attr("fovy", Num(c.fovy_deg)) + "/>");
  }
  for (const Site& s : b.sites) {
    std::string t = "<site" + Attr("name", s.name) + Attr("type", s.type) +
                    Attr("size", Nums(s.size)) + Attr("pos", Vec(s.pos));
    if (!IsIdentity(s.quat)) t += Attr("quat", QuatStr(s.quat));
    if (s.rgba) t += Attr("rgba", Vec(*s.rgba));
    t += Attr("group", std::to_string(s.group));
    w.Line(ind, t + "/>");
  }
  for (const Geom& g : b.geoms) WriteGeom(w, ind, g);
  for (const Body& c : b.children) {
    std::string s = "<body";
    if (!c.name.empty()) s += Attr("name", c.name);
    s += Attr("pos", Vec(c.pos));
    if (!IsIdentity(c.quat)) s += Attr("quat", QuatStr(c.quat));
    if (c.mocap) s += Attr("mocap", "true");
    w.Line(ind, s + ">");
    WriteBodyContents(w, ind + 1, c);
    w.Line(ind, "</body>");
  }
}

// Bounds of a geom in its body's frame.
Aabb GeomBounds(const Geom& g, const MjcfDocument* doc) {
  Aabb box;
  auto sz = [&](size_t i) { return i < g.size.size() ? g.size[i] : 0.0; };
  if (g.fromto) {
    const auto& f = *g.fromto;
    const Eigen::Vector3d a(f[0], f[1], f[2]), b(f[3], f[4], f[5]);
    const double r = sz(0);
    box.Extend(a - Eigen::Vector3d::Constant(r));
    box.Extend(a + Eigen::Vector3d::Constant(r));
    box.Extend(b - Eigen::Vector3d::Constant(r));
    box.Extend(b + Eigen::Vector3d::Constant(r));
    return box;
  }
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> pts;
  if (g.type == "sphere")
    half.setConstant(sz(0));
  else if (g.type == "box" || g.type == "ellipsoid")
    half = {sz(0), sz(1), sz(2)};
  else if (g.type == "capsule")
    half = {sz(0), sz(0), sz(1) + sz(0)};
  else if (g.type == "cylinder")
    half = {sz(0), sz(0), sz(1)};
  else if (g.type == "plane")
    half = {sz(0), sz(1), 0};
  else if (g.type == "mesh" && doc) {
    if (const Mesh* m = doc->FindMesh(g.mesh)) pts = m->vertices;
  }
  if (pts.empty()) {
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        for (int sz2 : {-1, 1}) pts.push_back(half.cwiseProduct(Eigen::Vector3d(sx, sy, sz2)));
  }
  for (const auto& p : pts) box.Extend(g.pos + g.quat * p);
  return box;
}

}  // namespace

std::string Num(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("non-finite number in MJCF document");
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6f", v);
  std::string s(buf);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0" || s.empty()) s = "0";
  return s;
}

bool Aabb::Intersects(const Aabb& o, double tolerance) const {
  if (empty() || o.empty()) return false;
  for (int i = 0; i < 3; ++i) {
    if (std::min(hi[i], o.hi[i]) - std::max(lo[i], o.lo[i]) <= tolerance) return false;
  }
  return true;
}

Aabb Body::Bounds(const MjcfDocument* doc) const {
  Aabb local;
  for (const Geom& g : geoms) local.Extend(GeomBounds(g, doc));
  for (const Body& c : children) local.Extend(c.Bounds(doc));
  Aabb out;
  if (local.empty()) return out;
  for (int sx : {0, 1})
    for (int sy : {0, 1})
      for (int sz : {0, 1}) {
        const Eigen::Vector3d corner(sx ? local.hi.x() : local.lo.x(),
                                     sy ? local.hi.y() : local.lo.y(),
                                     sz ? local.hi.z() : local.lo.z());
        out.Extend(pos + quat * corner);
      }
  return out;
}

void Body::Place(const Eigen::Vector3d& p, double yaw_rad) {
  pos = p;
  quat = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

void MjcfDocument::AddFile(const std::string& relative_path, std::string bytes) {
  auto [it, inserted] = files_.try_emplace(relative_path, std::move(bytes));
  if (!inserted && it->second != bytes) {
    throw std::invalid_argument("asset file '" + relative_path +
                                "' added twice with different content");
  }
}

bool MjcfDocument::HasMaterial(const std::string& name) const {
  for (const auto& m : materials)
    if (m.name == name) return true;
  return false;
}
bool MjcfDocument::HasTexture(const std::string& name) const {
  for (const auto& t : textures)
    if (t.name == name) return true;
  return false;
}
const Mesh* MjcfDocument::FindMesh(const std::string& name) const {
  for (const auto& m : meshes)
    if (m.name == name) return &m;
  return nullptr;
}

std::string MjcfDocument::ToXml() const {
  Writer w;
  w.Line(0, "<mujoco" + Attr("model", model_name) + ">");
  w.Line(1, "<compiler angle=\"radian\" meshdir=\".\" texturedir=\".\"/>");
  w.Line(1, "<option" + Attr("timestep", Num(timestep)) + "/>");
  if (extent) w.Line(1, "<statistic" + Attr("extent", Num(*extent)) + "/>");
  w.Line(1, "<visual>");
  w.Line(2, "<global" + Attr("offwidth", std::to_string(offwidth)) +
                Attr("offheight", std::to_string(offheight)) + Attr("fovy", Num(fovy_deg)) + "/>");
  w.Line(2, "<quality" + Attr("shadowsize", std::to_string(shadowsize)) + "/>");
  w.Line(2, "<map" + Attr("znear", Num(znear)) + Attr("zfar", Num(zfar)) + "/>");
  w.Line(2, "<headlight" + Attr("ambient", Vec(headlight_ambient)) +
                Attr("diffuse", Vec(headlight_diffuse)) + "/>");
  w.Line(1, "</visual>");
  w.Line(1, "<asset>");
  for (const Texture& t : textures) {
    std::string s = "<texture" + Attr("name", t.name) + Attr("type", t.type);
    if (!t.file.empty()) {
      s += Attr("file", t.file);
    } else {
      s += Attr("builtin", t.builtin.empty() ? "flat" : t.builtin) + Attr("rgb1", Vec(t.rgb1)) +
           Attr("rgb2", Vec(t.rgb2)) + Attr("width", std::to_string(t.width)) +
           Attr("height", std::to_string(t.height));
    }
    s += Extra(t.extra);
    w.Line(2, s + "/>");
  }
  for (const Material& m : materials) {
    std::string s = "<material" + Attr("name", m.name);
    if (!m.texture.empty()) s += Attr("texture", m.texture) + Attr("texrepeat", Vec(m.texrepeat));
    if (m.texuniform) s += Attr("texuniform", "true");
    s += Attr("rgba", Vec(m.rgba)) + Attr("specular", Num(m.specular)) +
         Attr("shininess", Num(m.shininess));
    if (m.reflectance > 0) s += Attr("reflectance", Num(m.reflectance));
    if (m.emission > 0) s += Attr("emission", Num(m.emission));
    w.Line(2, s + "/>");
  }
  for (const Mesh& m : meshes) {
    std::string s = "<mesh" + Attr("name", m.name) + Attr("file", m.file);
    if (m.scale != Eigen::Vector3d::Ones()) s += Attr("scale", Vec(m.scale));
    w.Line(2, s + "/>");
  }
  w.Line(1, "</asset>");
  w.Line(1, "<worldbody>");
  WriteBodyContents(w, 2, worldbody);
  w.Line(1, "</worldbody>");
  w.Line(0, "</mujoco>");
  return w.os.str();
}

MjModelPtr LoadDocument(const MjcfDocument& doc, const std::string& name) {
  return LoadModelFromMemory(doc.ToXml(), doc.files(), name);
}

void MjcfDocument::Write(const std::filesystem::path& dir, const std::string& xml_name) const {
  const std::string xml = ToXml();
  RemoveStaleTemporaries(dir, /*recursive=*/true);  // what a killed export left
  AtomicFileSet out(dir);
  for (const auto& [path, bytes] : files_) {
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(dir / parent, ec);
      if (ec)
        throw OutputError((dir / parent).string() + ": cannot create folder (" + ec.message() +
                          ")");
    }
    out.AddText(path, bytes);
  }
  out.AddText(xml_name, xml);
  out.Commit();
}

}  // namespace mjr::scenes
