#include "scenes/clutter.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

#include "scenes/asset_util.h"
#include "scenes/face_texture.h"
#include "scenes/mesh_builder.h"

namespace mjr::scenes {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::Vector4d;
using internal::Finish;
using internal::PickColour;
using internal::Prim;
using internal::Rgba;
using internal::Segment;
using internal::Shade;

const Quaterniond kI = Quaterniond::Identity();
// Rotation making a cylinder's axis (z) point along y, for wheels and tyres.
const Quaterniond kAxisY(AngleAxisd(M_PI / 2, Vector3d::UnitX()));

const std::vector<Vector3d> kCarPaints = {{0.75, 0.1, 0.1}, {0.1, 0.2, 0.5},    {0.9, 0.9, 0.9},
                                          {0.1, 0.1, 0.1},  {0.55, 0.55, 0.58}, {0.2, 0.4, 0.25},
                                          {0.8, 0.65, 0.1}, {0.35, 0.2, 0.15}};
const std::vector<Vector3d> kWoods = {
    {0.55, 0.36, 0.2}, {0.4, 0.25, 0.13}, {0.7, 0.52, 0.32}, {0.78, 0.65, 0.45}, {0.9, 0.88, 0.84}};
const std::vector<Vector3d> kBright = {{0.85, 0.1, 0.1}, {0.1, 0.35, 0.75}, {0.95, 0.8, 0.1},
                                       {0.15, 0.6, 0.2}, {0.95, 0.5, 0.1},  {0.9, 0.9, 0.9},
                                       {0.5, 0.2, 0.6}};
const std::vector<Vector3d> kGreys = {
    {0.55, 0.53, 0.5}, {0.45, 0.43, 0.4}, {0.62, 0.58, 0.52}, {0.4, 0.36, 0.32}, {0.7, 0.68, 0.64}};

cv::Scalar Bgr(const Vector3d& c) { return cv::Scalar(255 * c.z(), 255 * c.y(), 255 * c.x()); }
cv::Scalar Bgr(const Vector4d& c) { return Bgr(Vector3d(c.head<3>())); }

// Paints a picture: a landscape, abstract shapes or a portrait (a face: a confuser).
cv::Mat PaintPicture(Rng& rng, const std::string& variant, int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  if (variant == "portrait") {
    FaceStyle face = RandomFaceStyle(rng);
    face.dust = face.soot = face.blood = 0;
    const cv::Mat tex = PaintFaceTexture(face, 128);
    // The front half of the head map (azimuth -90..90) reads as a flat portrait.
    cv::Mat front = tex(cv::Rect(tex.cols / 4, 0, tex.cols / 2, tex.rows)).clone();
    const Vector4d bg = PickColour(rng, kBright, 0.2);
    img.setTo(Bgr(Shade(bg, 0.5)));
    cv::Mat face_img;
    cv::resize(front, face_img, cv::Size(w * 7 / 10, h * 8 / 10));
    cv::Mat mask(face_img.size(), CV_8UC1, cv::Scalar(0));
    cv::ellipse(mask, cv::Point(mask.cols / 2, mask.rows / 2),
                cv::Size(mask.cols * 4 / 10, mask.rows / 2), 0, 0, 360, cv::Scalar(255), -1,
                cv::LINE_AA);
    face_img.copyTo(img(cv::Rect((w - face_img.cols) / 2, h / 10, face_img.cols, face_img.rows)),
                    mask);
  } else if (variant == "landscape") {
    const double horizon = rng.Uniform(0.35, 0.6) * h;
    const Vector4d sky = PickColour(rng, {{0.5, 0.7, 0.95}, {0.95, 0.6, 0.4}, {0.7, 0.75, 0.8}});
    const Vector4d land = PickColour(rng, {{0.3, 0.5, 0.2}, {0.7, 0.6, 0.4}, {0.2, 0.3, 0.5}});
    img.setTo(Bgr(sky));
    cv::rectangle(img, cv::Rect(0, static_cast<int>(horizon), w, h), Bgr(land), -1);
    for (int i = 0; i < 4; ++i) {  // hills
      const int cx = static_cast<int>(rng.Uniform(0, w));
      const int rx = static_cast<int>(rng.Uniform(0.15, 0.4) * w);
      const int ry = static_cast<int>(rng.Uniform(0.08, 0.25) * h);
      cv::ellipse(img, cv::Point(cx, static_cast<int>(horizon)), cv::Size(rx, ry), 0, 180, 360,
                  Bgr(Shade(land, 0.7 + 0.1 * i)), -1, cv::LINE_AA);
    }
    const int sx = static_cast<int>(rng.Uniform(0.1, 0.9) * w);
    const int sy = static_cast<int>(rng.Uniform(0.05, 0.25) * h);
    cv::circle(img, cv::Point(sx, sy), std::max(2, w / 14), cv::Scalar(120, 230, 255), -1,
               cv::LINE_AA);
  } else {  // abstract
    img.setTo(Bgr(PickColour(rng, kBright, 0.2)));
    const int n = static_cast<int>(rng.UniformInt(5, 12));
    for (int i = 0; i < n; ++i) {
      const Vector4d c = PickColour(rng, kBright, 0.2);
      const int x = static_cast<int>(rng.Uniform(0, w)), y = static_cast<int>(rng.Uniform(0, h));
      const int r = static_cast<int>(rng.Uniform(0.05, 0.3) * w);
      if (rng.Bernoulli(0.5)) {
        cv::circle(img, cv::Point(x, y), r, Bgr(c), -1, cv::LINE_AA);
      } else {
        cv::rectangle(img, cv::Rect(x - r, y - r / 2, 2 * r, r), Bgr(c), -1, cv::LINE_AA);
      }
    }
  }
  return img;
}

// Paints a poster: a title band, text-like bars and a picture.
cv::Mat PaintPoster(Rng& rng, int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  const Vector4d paper =
      PickColour(rng, {{0.95, 0.95, 0.92}, {0.95, 0.9, 0.6}, {0.2, 0.2, 0.25}, {0.8, 0.15, 0.1}});
  const Vector4d ink = paper.head<3>().sum() > 1.5 ? Rgba(0.1, 0.1, 0.12) : Rgba(0.95, 0.95, 0.9);
  img.setTo(Bgr(paper));
  const Vector4d accent = PickColour(rng, kBright);
  cv::rectangle(img, cv::Rect(0, 0, w, h / 6), Bgr(accent), -1);
  const std::string variant =
      rng.Pick(std::vector<std::string>{"landscape", "abstract", "portrait"});
  const cv::Mat pic = PaintPicture(rng, variant, w * 8 / 10, h * 4 / 10);
  pic.copyTo(img(cv::Rect(w / 10, h / 5, pic.cols, pic.rows)));
  for (int i = 0; i < 6; ++i) {  // lines of "text"
    const int y = h * 64 / 100 + i * h / 20;
    const int len = static_cast<int>(rng.Uniform(0.4, 0.8) * w);
    cv::rectangle(img, cv::Rect(w / 10, y, len, std::max(1, h / 60)), Bgr(ink), -1);
  }
  cv::putText(img, "AB", cv::Point(w / 10, h / 8), cv::FONT_HERSHEY_SIMPLEX, w / 180.0, Bgr(ink),
              std::max(1, w / 60), cv::LINE_AA);
  return img;
}

// Paints a round road sign: prohibition (red ring), mandatory (blue disc) or a number.
cv::Mat PaintRoundSign(Rng& rng, int s) {
  cv::Mat img(s, s, CV_8UC3, cv::Scalar(200, 200, 200));
  const cv::Point c(s / 2, s / 2);
  const int kind = static_cast<int>(rng.UniformInt(0, 3));
  if (kind == 0) {  // no entry: red disc, white bar
    cv::circle(img, c, s / 2, cv::Scalar(30, 30, 200), -1, cv::LINE_AA);
    cv::rectangle(img, cv::Rect(s / 6, s * 2 / 5, s * 2 / 3, s / 5), cv::Scalar(250, 250, 250), -1);
  } else if (kind == 1) {  // speed limit: red ring, number
    cv::circle(img, c, s / 2, cv::Scalar(30, 30, 200), -1, cv::LINE_AA);
    cv::circle(img, c, s * 4 / 10, cv::Scalar(250, 250, 250), -1, cv::LINE_AA);
    const int v = 10 * static_cast<int>(rng.UniformInt(2, 9));
    cv::putText(img, std::to_string(v), cv::Point(s / 5, s * 63 / 100), cv::FONT_HERSHEY_DUPLEX,
                s / 70.0, cv::Scalar(10, 10, 10), std::max(2, s / 30), cv::LINE_AA);
  } else if (kind == 2) {  // mandatory direction: blue disc, white arrow
    cv::circle(img, c, s / 2, cv::Scalar(160, 70, 20), -1, cv::LINE_AA);
    cv::arrowedLine(img, cv::Point(s / 2, s * 8 / 10), cv::Point(s / 2, s / 5),
                    cv::Scalar(250, 250, 250), s / 10, cv::LINE_AA, 0, 0.4);
  } else {  // no stopping: blue disc, red ring and cross
    cv::circle(img, c, s / 2, cv::Scalar(30, 30, 200), -1, cv::LINE_AA);
    cv::circle(img, c, s * 4 / 10, cv::Scalar(160, 70, 20), -1, cv::LINE_AA);
    cv::line(img, cv::Point(s / 4, s / 4), cv::Point(s * 3 / 4, s * 3 / 4), cv::Scalar(30, 30, 200),
             s / 12, cv::LINE_AA);
    cv::line(img, cv::Point(s * 3 / 4, s / 4), cv::Point(s / 4, s * 3 / 4), cv::Scalar(30, 30, 200),
             s / 12, cv::LINE_AA);
  }
  return img;
}

Body Car(MjcfDocument& doc, const std::string& name, Rng& rng) {
  Body b;
  const double L = rng.Uniform(3.8, 4.8), W = rng.Uniform(1.65, 1.9),
               body_h = rng.Uniform(0.55, 0.7);
  const double clearance = rng.Uniform(0.18, 0.25), r = rng.Uniform(0.29, 0.35),
               tw = rng.Uniform(0.09, 0.12);
  const double cabin_h = rng.Uniform(0.45, 0.6), cabin_l = L * rng.Uniform(0.45, 0.55),
               cabin_x = -L * rng.Uniform(0.02, 0.1);
  const Vector4d paint = PickColour(rng, kCarPaints);
  const std::string gloss = Finish(doc, "plastic"), glass = Finish(doc, "glass"),
                    matte = Finish(doc, "matte");
  const Vector4d dark_glass = Rgba(0.08, 0.1, 0.12);
  const double z0 = clearance + body_h / 2;
  b.geoms.push_back(
      Prim(name + "/body", "box", {L / 2, W / 2, body_h / 2}, {0, 0, z0}, kI, paint, gloss));
  const double cz = clearance + body_h + cabin_h / 2;
  b.geoms.push_back(Prim(name + "/cabin/body", "box", {cabin_l / 2, W / 2 - 0.08, cabin_h / 2},
                         {cabin_x, 0, cz}, kI, paint, gloss));
  // Windows: dark panes standing just proud of the cabin.
  b.geoms.push_back(Prim(name + "/windscreen/window", "box",
                         {0.01, W / 2 - 0.12, cabin_h / 2 - 0.06},
                         {cabin_x + cabin_l / 2 + 0.005, 0, cz}, kI, dark_glass, glass));
  b.geoms.push_back(Prim(name + "/rear_window/window", "box",
                         {0.01, W / 2 - 0.12, cabin_h / 2 - 0.06},
                         {cabin_x - cabin_l / 2 - 0.005, 0, cz}, kI, dark_glass, glass));
  for (double sy : {-1.0, 1.0}) {
    b.geoms.push_back(Prim(name + "/side_window_" + (sy > 0 ? "l" : "r") + "/window", "box",
                           {cabin_l / 2 - 0.08, 0.01, cabin_h / 2 - 0.06},
                           {cabin_x, sy * (W / 2 - 0.075), cz}, kI, dark_glass, glass));
  }
  // Wheels: tyre and hub cap (the round, face-like confuser), named "wheel".
  const Vector4d hub = PickColour(rng, {{0.75, 0.75, 0.78}, {0.3, 0.3, 0.32}, {0.6, 0.6, 0.55}});
  int k = 0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const Vector3d p(sx * (L / 2 - r - 0.25), sy * (W / 2 - tw), r);
      const std::string n = std::to_string(k++);
      b.geoms.push_back(Prim(name + "/tyre_" + n + "/wheel", "cylinder", {r, tw}, p, kAxisY,
                             Rgba(0.05, 0.05, 0.05), matte));
      b.geoms.push_back(Prim(name + "/hub_" + n + "/wheel", "cylinder", {r * 0.62, 0.008},
                             p + Vector3d(0, sy * (tw + 0.004), 0), kAxisY, hub,
                             Finish(doc, "metal")));
    }
  // Lights and bumpers.
  for (double sy : {-1.0, 1.0}) {
    b.geoms.push_back(Prim("", "box", {0.01, 0.12, 0.05},
                           {L / 2 + 0.005, sy * (W / 2 - 0.2), z0 + body_h * 0.2}, kI,
                           Rgba(0.95, 0.95, 0.85), glass));
    b.geoms.push_back(Prim("", "box", {0.01, 0.12, 0.05},
                           {-L / 2 - 0.005, sy * (W / 2 - 0.2), z0 + body_h * 0.2}, kI,
                           Rgba(0.7, 0.05, 0.05), glass));
  }
  for (double sx : {-1.0, 1.0}) {
    b.geoms.push_back(Prim("", "box", {0.05, W / 2, 0.06},
                           {sx * (L / 2 + 0.02), 0, clearance + 0.08}, kI, Rgba(0.1, 0.1, 0.1),
                           matte));
  }
  return b;
}

}  // namespace

const std::vector<std::string>& ClutterKinds() {
  static const std::vector<std::string> k = {"car",    "tyre",   "ball",   "round_sign", "picture",
                                             "poster", "table",  "desk",   "shelf",      "box",
                                             "barrel", "debris", "rubble", "door",       "window"};
  return k;
}

const std::vector<std::string>& ClutterVariants(const std::string& kind) {
  static const std::map<std::string, std::vector<std::string>> kVariants = {
      {"car", {"sedan", "hatchback", "van"}},
      {"tyre", {"upright", "flat"}},
      {"ball", {"plain", "checker"}},
      {"round_sign", {"pole", "wall"}},
      {"picture", {"landscape", "abstract", "portrait"}},
      {"poster", {"default"}},
      {"table", {"rectangular", "round"}},
      {"desk", {"pedestal", "plain"}},
      {"shelf", {"bookcase", "metal"}},
      {"box", {"cardboard", "crate"}},
      {"barrel", {"drum", "plastic"}},
      {"debris", {"default"}},
      {"rubble", {"pile", "slab"}},
      {"door", {"closed", "open"}},
      {"window", {"default"}},
  };
  const auto it = kVariants.find(kind);
  if (it == kVariants.end()) throw std::invalid_argument("unknown asset kind '" + kind + "'");
  return it->second;
}

Body MakeClutter(MjcfDocument& doc, const std::string& kind, const std::string& id, Rng& rng,
                 const AssetOptions& options) {
  const auto& variants = ClutterVariants(kind);
  const std::string variant = options.variant.empty() ? rng.Pick(variants) : options.variant;
  bool known = false;
  for (const auto& v : variants) known = known || v == variant;
  if (!known)
    throw std::invalid_argument("asset '" + kind + "': unknown variant '" + variant + "'");
  const std::string name = kind + ":" + id;
  const std::string prefix = internal::AssetPrefix(kind, id);
  const std::string matte = Finish(doc, "matte"), wood = Finish(doc, "wood"),
                    metal = Finish(doc, "metal"), plastic = Finish(doc, "plastic"),
                    glass = Finish(doc, "glass");
  auto pn = [&](const std::string& what, int k, const std::string& p) {
    return name + "/" + what + "_" + std::to_string(k) + "/" + p;
  };
  Body b;

  if (kind == "car") {
    b = Car(doc, name, rng);
    if (variant == "van") {  // a taller cabin reaching the front
      for (Geom& g : b.geoms) {
        if (g.name == name + "/cabin/body") {
          g.size[0] *= 1.5;
          g.size[2] *= 1.4;
          g.pos.z() += g.size[2] * 0.4 / 1.4;
        }
      }
    } else if (variant == "hatchback") {
      for (Geom& g : b.geoms) {
        if (g.name == name + "/body") g.size[0] *= 0.9;
      }
    }
  } else if (kind == "tyre") {
    const double r = rng.Uniform(0.28, 0.4), tw = rng.Uniform(0.08, 0.13);
    const Quaterniond q = variant == "upright" ? kAxisY : kI;
    const Vector3d c = variant == "upright" ? Vector3d(0, 0, r) : Vector3d(0, 0, tw);
    const Vector3d axis = q * Vector3d::UnitZ();
    b.geoms.push_back(
        Prim(name + "/tyre", "cylinder", {r, tw}, c, q, Rgba(0.05, 0.05, 0.05), matte));
    for (double s : {-1.0, 1.0}) {  // the hole: a darker inset disc on each side
      b.geoms.push_back(Prim("", "cylinder", {r * 0.55, 0.004}, c + axis * (s * (tw + 0.002)), q,
                             Rgba(0.01, 0.01, 0.01), matte));
      b.geoms.push_back(Prim("", "cylinder", {r * 0.62, 0.002}, c + axis * (s * (tw + 0.001)), q,
                             Rgba(0.12, 0.12, 0.12), matte));
    }
  } else if (kind == "ball") {
    const double r = rng.Uniform(0.08, 0.35);
    const Vector4d c1 = PickColour(rng, kBright), c2 = PickColour(rng, kBright);
    Geom g = Prim(name + "/ball", "sphere", {r}, {0, 0, r}, kI, c1, plastic);
    if (variant == "checker") {
      Texture t;
      t.name = prefix + "_ball";
      t.type = "cube";
      t.builtin = "checker";
      t.rgb1 = c1.head<3>();
      t.rgb2 = c2.head<3>();
      t.width = t.height = 64;
      doc.textures.push_back(t);
      Material m;
      m.name = t.name;
      m.texture = t.name;
      m.specular = 0.4;
      m.shininess = 0.5;
      doc.materials.push_back(m);
      g.material = m.name;
      g.rgba.reset();
    }
    b.geoms.push_back(g);
  } else if (kind == "round_sign") {
    const double r = rng.Uniform(0.25, 0.4);
    const std::string mat =
        AddTexturedMaterial(doc, prefix + "_sign", PaintRoundSign(rng, 128), 0.4, 0.4);
    const std::string mesh = AddMesh(doc, prefix + "_disc", MakeTexturedDisc(r, 0.01, 32));
    const double centre_z = variant == "pole" ? rng.Uniform(1.8, 2.4) : r;
    Geom g;
    g.name = name + "/sign";
    g.type = "mesh";
    g.mesh = mesh;
    g.material = mat;
    g.pos = {0, 0, centre_z};
    b.geoms.push_back(g);
    if (variant == "pole") {
      b.geoms.push_back(Segment(name + "/pole", {-0.04, 0, 0}, {-0.04, 0, centre_z + r * 0.5}, 0.03,
                                Rgba(0.6, 0.6, 0.62), metal, "cylinder"));
    }
  } else if (kind == "picture" || kind == "poster") {
    const bool poster = kind == "poster";
    const double w = poster ? rng.Uniform(0.5, 0.8) : rng.Uniform(0.3, 1.0);
    const double h = poster ? w * 1.41 : w * rng.Uniform(0.6, 1.4);
    const int tw = 128, th = std::max(32, static_cast<int>(std::lround(128 * h / w)));
    const cv::Mat img = poster ? PaintPoster(rng, tw, th) : PaintPicture(rng, variant, tw, th);
    const std::string mat = AddTexturedMaterial(doc, prefix + "_image", img, 0.1, 0.1);
    const double t = poster ? 0.004 : rng.Uniform(0.015, 0.03);
    const std::string mesh = AddMesh(doc, prefix + "_plate", MakeTexturedPlate(w, h, t));
    Geom g;
    g.name = name + "/image";
    g.type = "mesh";
    g.mesh = mesh;
    g.material = mat;
    g.pos = {t / 2, 0, h / 2};
    b.geoms.push_back(g);
    if (!poster) {  // a frame around the canvas
      const Vector4d f = PickColour(rng, kWoods);
      const double fw = rng.Uniform(0.02, 0.05), ft = t + 0.01;
      b.geoms.push_back(Prim(name + "/frame_t/frame", "box", {ft / 2, w / 2 + fw, fw / 2},
                             {ft / 2, 0, h + fw / 2}, kI, f, wood));
      b.geoms.push_back(Prim(name + "/frame_b/frame", "box", {ft / 2, w / 2 + fw, fw / 2},
                             {ft / 2, 0, -fw / 2}, kI, f, wood));
      b.geoms.push_back(Prim(name + "/frame_l/frame", "box", {ft / 2, fw / 2, h / 2},
                             {ft / 2, w / 2 + fw / 2, h / 2}, kI, f, wood));
      b.geoms.push_back(Prim(name + "/frame_r/frame", "box", {ft / 2, fw / 2, h / 2},
                             {ft / 2, -w / 2 - fw / 2, h / 2}, kI, f, wood));
    }
  } else if (kind == "table" || kind == "desk") {
    const bool desk = kind == "desk";
    const double L = desk ? rng.Uniform(1.2, 1.8) : rng.Uniform(0.8, 1.8);
    const double D = desk ? rng.Uniform(0.6, 0.8) : rng.Uniform(0.7, 1.0);
    const double H = rng.Uniform(0.72, 0.76), t = rng.Uniform(0.025, 0.04);
    const Vector4d top = PickColour(rng, kWoods);
    const Vector4d legs =
        rng.Bernoulli(0.5) ? top : PickColour(rng, {{0.2, 0.2, 0.22}, {0.6, 0.6, 0.62}});
    // Desks have their long side along y, the user at +x.
    if (kind == "table" && variant == "round") {
      const double r = std::min(L, D) / 2;
      b.geoms.push_back(
          Prim(name + "/top", "cylinder", {r, t / 2}, {0, 0, H - t / 2}, kI, top, wood));
      b.geoms.push_back(
          Segment(name + "/leg", {0, 0, 0.03}, {0, 0, H - t}, 0.04, legs, metal, "cylinder"));
      b.geoms.push_back(
          Prim(name + "/foot/leg", "cylinder", {r * 0.5, 0.015}, {0, 0, 0.015}, kI, legs, metal));
    } else {
      const double lx = desk ? D : L, ly = desk ? L : D;
      b.geoms.push_back(
          Prim(name + "/top", "box", {lx / 2, ly / 2, t / 2}, {0, 0, H - t / 2}, kI, top, wood));
      if (desk && variant == "pedestal") {
        const double pw = rng.Uniform(0.35, 0.45);
        const double side = rng.Bernoulli(0.5) ? 1.0 : -1.0;
        b.geoms.push_back(
            Prim(name + "/pedestal/drawers", "box", {lx / 2 - 0.03, pw / 2, (H - t) / 2},
                 {0, side * (ly / 2 - pw / 2), (H - t) / 2}, kI, Shade(top, 0.9), wood));
        for (int i = 0; i < 3; ++i) {  // drawer handles
          b.geoms.push_back(
              Prim("", "box", {0.01, 0.05, 0.008},
                   {lx / 2 - 0.02, side * (ly / 2 - pw / 2), (H - t) * (0.2 + 0.3 * i)}, kI,
                   Rgba(0.7, 0.7, 0.7), metal));
        }
        b.geoms.push_back(Prim(name + "/panel/leg", "box", {lx / 2 - 0.03, 0.015, (H - t) / 2},
                               {0, -side * (ly / 2 - 0.02), (H - t) / 2}, kI, Shade(top, 0.9),
                               wood));
        b.geoms.push_back(Prim("", "box", {0.01, ly / 2 - pw, (H - t) * 0.3},
                               {-lx / 2 + 0.05, -side * pw / 2, (H - t) * 0.65}, kI,
                               Shade(top, 0.85), wood));
      } else {
        int k = 0;
        for (double sx : {-1.0, 1.0})
          for (double sy : {-1.0, 1.0})
            b.geoms.push_back(Prim(pn("leg", k++, "leg"), "box", {0.025, 0.025, (H - t) / 2},
                                   {sx * (lx / 2 - 0.05), sy * (ly / 2 - 0.05), (H - t) / 2}, kI,
                                   legs, wood));
      }
    }
  } else if (kind == "shelf") {
    const double W = rng.Uniform(0.6, 1.2), D = rng.Uniform(0.28, 0.4), H = rng.Uniform(1.2, 2.0);
    const int levels = static_cast<int>(rng.UniformInt(3, 5));
    const bool metal_shelf = variant == "metal";
    const Vector4d c = metal_shelf ? PickColour(rng, {{0.5, 0.5, 0.52}, {0.25, 0.3, 0.4}})
                                   : PickColour(rng, kWoods);
    const std::string fin = metal_shelf ? metal : wood;
    const double t = metal_shelf ? 0.01 : 0.02;
    // The open side faces +x.
    for (double sy : {-1.0, 1.0}) {
      b.geoms.push_back(Prim(pn("side", sy > 0 ? 0 : 1, "frame"), "box", {D / 2, t, H / 2},
                             {0, sy * (W / 2 - t), H / 2}, kI, c, fin));
    }
    if (!metal_shelf) {
      b.geoms.push_back(Prim(name + "/back/frame", "box", {0.005, W / 2, H / 2},
                             {-D / 2 + 0.005, 0, H / 2}, kI, Shade(c, 0.85), fin));
    }
    for (int i = 0; i < levels; ++i) {
      const double z = 0.05 + (H - 0.07) * i / (levels - 1);
      b.geoms.push_back(
          Prim(pn("board", i, "board"), "box", {D / 2, W / 2 - 2 * t, t}, {0, 0, z}, kI, c, fin));
      if (i == levels - 1) break;
      // Books or boxes on each board, as a few blocks of colour.
      const double gap = (H - 0.07) / (levels - 1);
      double y = -W / 2 + 2 * t + 0.01;
      while (true) {
        const double bw = rng.Uniform(0.08, 0.3), bh = gap * rng.Uniform(0.5, 0.85),
                     bd = D * rng.Uniform(0.6, 0.9);
        if (y + bw > W / 2 - 2 * t - 0.01) break;
        const Vector4d bc = PickColour(rng, kBright, 0.25);
        if (rng.Bernoulli(0.8)) {
          b.geoms.push_back(Prim("", "box", {bd / 2, bw / 2, bh / 2},
                                 {D / 2 - bd / 2 - 0.01, y + bw / 2, z + t + bh / 2}, kI,
                                 Shade(bc, 0.7), matte));
        }
        y += bw + rng.Uniform(0.0, 0.06);
      }
    }
  } else if (kind == "box") {
    const double sx = rng.Uniform(0.2, 0.8), sy = rng.Uniform(0.2, 0.8),
                 sz = rng.Uniform(0.15, 0.7);
    if (variant == "cardboard") {
      const Vector4d c = PickColour(rng, {{0.62, 0.46, 0.3}, {0.7, 0.55, 0.38}, {0.55, 0.4, 0.26}});
      b.geoms.push_back(
          Prim(name + "/box", "box", {sx / 2, sy / 2, sz / 2}, {0, 0, sz / 2}, kI, c, matte));
      b.geoms.push_back(Prim("", "box", {sx / 2 + 0.002, 0.025, 0.002}, {0, 0, sz + 0.002}, kI,
                             Rgba(0.8, 0.7, 0.5), plastic));
    } else {
      const Vector4d c = PickColour(rng, kWoods);
      b.geoms.push_back(
          Prim(name + "/box", "box", {sx / 2, sy / 2, sz / 2}, {0, 0, sz / 2}, kI, c, wood));
      for (double s : {-1.0, 1.0}) {  // slats on the front and back faces
        b.geoms.push_back(Prim("", "box", {0.01, sy / 2, 0.03}, {s * (sx / 2 + 0.01), 0, sz * 0.3},
                               kI, Shade(c, 0.8), wood));
        b.geoms.push_back(Prim("", "box", {0.01, sy / 2, 0.03}, {s * (sx / 2 + 0.01), 0, sz * 0.7},
                               kI, Shade(c, 0.8), wood));
      }
    }
  } else if (kind == "barrel") {
    const double r = variant == "drum" ? 0.29 : rng.Uniform(0.2, 0.3);
    const double h = variant == "drum" ? 0.88 : rng.Uniform(0.6, 0.9);
    const Vector4d c = PickColour(rng, kBright);
    b.geoms.push_back(Prim(name + "/barrel", "cylinder", {r, h / 2}, {0, 0, h / 2}, kI, c,
                           variant == "drum" ? metal : plastic));
    for (double f : {0.33, 0.66}) {
      b.geoms.push_back(
          Prim("", "cylinder", {r + 0.008, 0.012}, {0, 0, h * f}, kI, Shade(c, 0.8), metal));
    }
    b.geoms.push_back(
        Prim("", "cylinder", {r * 0.15, 0.006}, {r * 0.5, 0, h + 0.006}, kI, Shade(c, 0.6), metal));
  } else if (kind == "debris") {
    // Planks, pipes and chunks scattered over about a square metre.
    const int n = static_cast<int>(rng.UniformInt(5, 10));
    for (int i = 0; i < n; ++i) {
      const double v[5] = {rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), rng.Uniform(0, M_PI),
                           rng.Uniform(0.3, 1.2), rng.Uniform()};
      const Quaterniond q = internal::Yaw(v[2]);
      if (v[4] < 0.4) {  // plank
        const Vector4d c = PickColour(rng, kWoods);
        b.geoms.push_back(Prim(pn("piece", i, "debris"), "box", {v[3] / 2, 0.05, 0.012},
                               {v[0], v[1], 0.012 + 0.025 * (i % 3)}, q, Shade(c, 0.8), wood));
      } else if (v[4] < 0.7) {  // pipe
        const Vector3d d = q * Vector3d(v[3] / 2, 0, 0);
        b.geoms.push_back(Segment(pn("piece", i, "debris"), Vector3d(v[0], v[1], 0.03) - d,
                                  Vector3d(v[0], v[1], 0.03) + d, 0.03, Rgba(0.5, 0.5, 0.52), metal,
                                  "cylinder"));
      } else {  // chunk
        const Vector4d c = PickColour(rng, kGreys);
        const double s = v[3] * 0.15;
        b.geoms.push_back(Prim(pn("piece", i, "debris"), "box", {s, s * 0.8, s * 0.6},
                               {v[0], v[1], s * 0.6}, q, c, matte));
      }
    }
  } else if (kind == "rubble") {
    // A mound of concrete chunks (bigger ones at the bottom) with bits of rebar, or one
    // broken slab on a heap.
    const double R = rng.Uniform(0.6, 1.2);
    const int n = static_cast<int>(rng.UniformInt(12, 20));
    for (int i = 0; i < n; ++i) {
      const double v[7] = {rng.Uniform(),        rng.Uniform(0, 2 * M_PI), rng.Uniform(0.12, 0.3),
                           rng.Uniform(0, M_PI), rng.Uniform(-0.4, 0.4),   rng.Uniform(0.5, 1.0),
                           rng.Uniform(0.3, 0.7)};
      const double rr = R * std::sqrt(v[0]);
      const double h = 0.6 * R * (1 - rr / R);  // mound height here
      const double s = v[2] * (1 - 0.4 * rr / R);
      const Vector3d p(rr * std::cos(v[1]), rr * std::sin(v[1]), std::max(s * v[6], h * v[5]));
      const Quaterniond q = internal::Yaw(v[3]) * Quaterniond(AngleAxisd(v[4], Vector3d::UnitX()));
      b.geoms.push_back(Prim(pn("chunk", i, "rubble"), "box", {s, s * 0.7, s * v[6]}, p, q,
                             PickColour(rng, kGreys), matte));
    }
    if (variant == "slab") {
      const double tilt = rng.Uniform(0.2, 0.5);
      b.geoms.push_back(Prim(name + "/slab/rubble", "box", {R * 0.9, R * 0.7, 0.08},
                             {0, 0, 0.4 * R}, Quaterniond(AngleAxisd(tilt, Vector3d::UnitY())),
                             PickColour(rng, kGreys), matte));
    }
    for (int i = 0; i < 3; ++i) {
      const double a = rng.Uniform(0, 2 * M_PI), e = rng.Uniform(0.3, 1.0);
      const Vector3d base(R * 0.3 * std::cos(a), R * 0.3 * std::sin(a), 0.2 * R);
      b.geoms.push_back(Segment(
          "", base,
          base + Vector3d(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e)) * 0.6,
          0.008, Rgba(0.35, 0.2, 0.12), metal));
    }
    // Keep every chunk above the floor.
    for (Geom& g : b.geoms) {
      Body one;
      one.geoms = {g};
      const Aabb gb = one.Bounds();
      if (gb.lo.z() < 0) {
        if (g.fromto) {
          (*g.fromto)[2] -= gb.lo.z();
          (*g.fromto)[5] -= gb.lo.z();
        } else {
          g.pos.z() -= gb.lo.z();
        }
      }
    }
  } else if (kind == "door") {
    // A door in its frame, as thick as a wall (0.12 m along x), hinged at -y.
    const double W = rng.Uniform(0.8, 1.0), H = rng.Uniform(2.0, 2.1), T = 0.12, fw = 0.06;
    const Vector4d frame = PickColour(rng, kWoods),
                   leaf = PickColour(
                       rng,
                       {{0.9, 0.9, 0.88}, {0.5, 0.33, 0.2}, {0.3, 0.35, 0.45}, {0.7, 0.2, 0.15}});
    b.geoms.push_back(Prim(name + "/jamb_l/frame", "box", {T / 2, fw / 2, H / 2},
                           {0, W / 2 + fw / 2, H / 2}, kI, frame, wood));
    b.geoms.push_back(Prim(name + "/jamb_r/frame", "box", {T / 2, fw / 2, H / 2},
                           {0, -W / 2 - fw / 2, H / 2}, kI, frame, wood));
    b.geoms.push_back(Prim(name + "/head/frame", "box", {T / 2, W / 2 + fw, fw / 2},
                           {0, 0, H + fw / 2}, kI, frame, wood));
    const double open = variant == "open" ? rng.Uniform(1.2, 1.5) : 0.0;
    const Quaterniond q = internal::Yaw(open);
    const Vector3d hinge(T / 2 - 0.025, -W / 2, 0);
    const Vector3d c = hinge + q * Vector3d(0, W / 2, H / 2);
    b.geoms.push_back(
        Prim(name + "/leaf", "box", {0.02, W / 2 - 0.005, H / 2 - 0.005}, c, q, leaf, wood));
    const Vector3d handle = hinge + q * Vector3d(0.04, W - 0.08, 1.0);
    b.geoms.push_back(Prim(name + "/handle/leaf", "box", {0.02, 0.06, 0.01}, handle, q,
                           Rgba(0.75, 0.75, 0.7), metal));
  } else if (kind == "window") {
    // A window frame with panes, as thick as a wall (0.12 m), bottom at the sill (z = 0).
    const double W = rng.Uniform(0.6, 1.6), H = rng.Uniform(0.8, 1.4), T = 0.12, fw = 0.05;
    const Vector4d frame = PickColour(rng, {{0.92, 0.92, 0.9}, {0.45, 0.3, 0.2}, {0.2, 0.2, 0.22}});
    b.geoms.push_back(Prim(name + "/sill/frame", "box", {T / 2 + 0.03, W / 2 + fw, 0.02},
                           {0.03, 0, 0.02}, kI, frame, wood));
    b.geoms.push_back(Prim(name + "/top/frame", "box", {T / 2, W / 2 + fw, fw / 2},
                           {0, 0, H - fw / 2}, kI, frame, wood));
    b.geoms.push_back(Prim(name + "/left/frame", "box", {T / 2, fw / 2, H / 2},
                           {0, W / 2 + fw / 2, H / 2}, kI, frame, wood));
    b.geoms.push_back(Prim(name + "/right/frame", "box", {T / 2, fw / 2, H / 2},
                           {0, -W / 2 - fw / 2, H / 2}, kI, frame, wood));
    const int mullions = W > 1.0 ? 1 : 0;
    if (mullions)
      b.geoms.push_back(Prim(name + "/mullion/frame", "box", {0.03, 0.02, H / 2 - 0.04},
                             {0, 0, H / 2}, kI, frame, wood));
    b.geoms.push_back(
        Prim(name + "/bar/frame", "box", {0.03, W / 2, 0.02}, {0, 0, H * 0.6}, kI, frame, wood));
    Geom pane = Prim(name + "/glass", "box", {0.005, W / 2, H / 2 - 0.04}, {0, 0, H / 2}, kI,
                     Rgba(0.6, 0.75, 0.85, 0.35), glass);
    b.geoms.push_back(pane);
  }
  b.name = name;
  internal::GroundAndCentre(b, doc);
  return b;
}

}  // namespace mjr::scenes
