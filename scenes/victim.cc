#include "scenes/victim.h"

#include <cmath>
#include <stdexcept>

#include "scenes/asset_util.h"
#include "scenes/face_texture.h"
#include "scenes/mesh_builder.h"

namespace mjr::scenes {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using internal::Finish;
using internal::Prim;
using internal::Rgba;
using internal::Segment;
using internal::Shade;

constexpr double kDeg = M_PI / 180.0;

// Clothing palettes, RGB.
const std::vector<Vector3d> kShirts = {
    {0.9, 0.9, 0.88},   {0.15, 0.25, 0.55}, {0.6, 0.1, 0.1},   {0.2, 0.45, 0.25},
    {0.35, 0.35, 0.38}, {0.08, 0.08, 0.1},  {0.85, 0.75, 0.2}, {0.95, 0.45, 0.1},
    {0.55, 0.7, 0.85},  {0.5, 0.3, 0.5},    {0.75, 0.55, 0.4}, {0.9, 0.9, 0.2},
};
const std::vector<Vector3d> kTrousers = {
    {0.15, 0.2, 0.35}, {0.1, 0.1, 0.12},  {0.6, 0.52, 0.38},  {0.35, 0.35, 0.35},
    {0.3, 0.22, 0.15}, {0.28, 0.32, 0.2}, {0.25, 0.35, 0.55},
};
const std::vector<Vector3d> kShoes = {
    {0.05, 0.05, 0.05}, {0.3, 0.18, 0.1}, {0.85, 0.85, 0.85}, {0.2, 0.2, 0.25}};
const std::vector<Vector3d> kGloves = {{0.5, 0.4, 0.2}, {0.15, 0.15, 0.15}, {0.8, 0.6, 0.1}};

// Joint angles of a posture in the victim's upright frame (face +x, left +y, up +z).
// Limb directions: `flex` swings the limb from hanging down towards +x (degrees),
// `abd` swings it away from the body's midline (degrees).
struct LimbAngles {
  double upper_flex = 5, upper_abd = 8, lower_flex = 15, lower_abd = 5;
};
struct LegAngles {
  double thigh_flex = 0, thigh_abd = 3, calf_flex = 0, foot_flex = 90;  // foot 90 = toes forward
};
struct PostureAngles {
  double spine_flex = 0;  // torso lean forward, degrees
  LimbAngles arm_left, arm_right;
  LegAngles leg_left, leg_right;
  double head_pitch = 0;  // extra head pitch of the posture (positive looks up), degrees
  Quaterniond root = Quaterniond::Identity();  // rotation of the whole figure
  bool head_level = false;                     // head faces +x upright whatever the root (buried)
};

// Direction of a limb: hanging (-z) swung by flex towards +x and by abd towards side s.
Vector3d LimbDir(double flex_deg, double abd_deg, double side) {
  const double f = flex_deg * kDeg, a = abd_deg * kDeg;
  const Vector3d d(std::sin(f), 0, -std::cos(f));
  return Vector3d(d.x(), side * std::sin(a) * std::abs(d.z()), d.z() * std::cos(a)).normalized();
}

PostureAngles Posture(const std::string& name, Rng& rng) {
  PostureAngles p;
  auto jitter = [&](double& v, double amount) { v += rng.Uniform(-amount, amount); };
  // Arm: upper flex, upper abduction, elbow bend (added to the flex), forearm abduction.
  auto arm = [&](double flex_lo, double flex_hi, double abd_lo, double abd_hi, double bend_lo,
                 double bend_hi) {
    LimbAngles a;
    a.upper_flex = rng.Uniform(flex_lo, flex_hi);
    a.upper_abd = rng.Uniform(abd_lo, abd_hi);
    a.lower_flex = a.upper_flex + rng.Uniform(bend_lo, bend_hi);
    a.lower_abd = a.upper_abd * 0.5;
    return a;
  };
  // Leg: thigh flex, knee bend (subtracted from the flex), foot direction.
  auto leg = [&](double flex_lo, double flex_hi, double bend_lo, double bend_hi, double foot) {
    LegAngles l;
    l.thigh_flex = rng.Uniform(flex_lo, flex_hi);
    l.thigh_abd = rng.Uniform(2, 7);
    l.calf_flex = l.thigh_flex - rng.Uniform(bend_lo, bend_hi);
    l.foot_flex = foot;
    return l;
  };
  if (name == "standing") {
    p.arm_left = arm(-5, 25, 4, 15, 5, 50);
    p.arm_right = arm(-5, 25, 4, 15, 5, 50);
    p.leg_left = leg(-5, 8, 0, 5, 90);
    p.leg_right = leg(-5, 8, 0, 5, 90);
  } else if (name == "sitting") {
    // Sitting on the floor, knees up, hands on the floor beside the hips or on the knees.
    p.spine_flex = rng.Uniform(-12, 10);
    // The calf drops from the knee as far as the thigh rose to it (calf flex = 180 -
    // thigh flex), so feet and seat both rest on the floor.
    p.leg_left = leg(100, 130, 0, 0, 90);
    p.leg_right = leg(95, 130, 0, 0, 90);
    for (LegAngles* l : {&p.leg_left, &p.leg_right})
      l->calf_flex = 180 - l->thigh_flex - rng.Uniform(0, 5);
    p.arm_left = arm(-30, -15, 30, 40, 0, 10);
    p.arm_right = arm(30, 55, 5, 12, 30, 50);
  } else if (name == "kneeling") {
    p.spine_flex = rng.Uniform(0, 20);
    p.leg_left = leg(0, 10, 95, 100, -90);
    p.leg_right = leg(0, 10, 95, 100, -90);
    p.arm_left = arm(10, 40, 5, 12, 30, 60);
    p.arm_right = arm(10, 40, 5, 12, 30, 60);
    p.head_pitch = rng.Uniform(-20, 5);
  } else if (name == "lying_back") {
    p.arm_left = arm(-10, 20, 10, 60, 0, 40);
    p.arm_right = arm(-10, 20, 10, 60, 0, 40);
    p.leg_left = leg(0, 20, 0, 20, 60);
    p.leg_right = leg(0, 10, 0, 10, 60);
    p.root = Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitY()));  // up -> -x, face -> +z
  } else if (name == "lying_front") {
    p.arm_left = arm(150, 170, 10, 30, 0, 10);
    p.arm_right = arm(-10, 10, 8, 20, 0, 10);
    p.leg_left = leg(0, 15, 0, 20, 10);
    p.leg_right = leg(0, 5, 0, 5, 10);
    p.head_pitch = rng.Uniform(30, 50);
    p.root = Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()));  // up -> +x, face -> -z
  } else if (name == "lying_side") {
    p.arm_left = arm(40, 80, 3, 8, 20, 50);
    p.arm_right = arm(60, 100, 3, 8, 10, 30);
    p.leg_left = leg(40, 70, 40, 70, 90);
    p.leg_right = leg(5, 25, 20, 40, 90);
    p.root = Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()));  // up -> -y, left -> +z
  } else if (name == "buried") {
    // Prone under rubble: the left arm reaches forward out of it, the head is lifted.
    p.arm_left = arm(165, 178, 5, 15, 0, 5);
    p.arm_right = arm(-10, 10, 8, 15, 0, 10);
    p.leg_left = leg(0, 10, 0, 10, 10);
    p.leg_right = leg(0, 5, 0, 5, 10);
    p.root = Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()));
    p.head_level = true;
  } else {
    throw std::invalid_argument("victim: unknown posture '" + name + "'");
  }
  jitter(p.spine_flex, 3);
  return p;
}

// A head mesh: an ellipsoid with a narrower jaw, a chin and a nose, radii in metres.
TriMesh HeadMesh(const Vector3d& r, double nose_scale) {
  TriMesh m = MakeUvEllipsoid(r, 48, 24);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const double az = (m.uvs[i].x() - 0.5) * 360.0, el = (m.uvs[i].y() - 0.5) * 180.0;
    Vector3d& p = m.positions[i];
    if (el < -5) {  // jaw tapers towards the chin
      const double t = std::min(1.0, (-5 - el) / 60.0);
      p.y() *= 1.0 - 0.28 * t;
      p.x() *= 1.0 - 0.06 * t;
    }
    // Nose bump, brow ridge and cheek bones push the surface out along the face.
    const double nose =
        0.13 * nose_scale * std::exp(-(az * az / 60.0 + (el + 9) * (el + 9) / 90.0));
    const double brow = 0.035 * std::exp(-(az * az / 500.0 + (el - 14) * (el - 14) / 20.0));
    const double socket =
        -0.03 *
        std::exp(-((std::abs(az) - 15) * (std::abs(az) - 15) / 40.0 + (el - 5) * (el - 5) / 25.0));
    p.x() += r.x() * (nose + brow + socket) * std::max(0.0, std::cos(az * kDeg));
  }
  return m;
}

std::string MarkRgb(const Eigen::Vector4d& c) {
  return Num(c[0]) + " " + Num(c[1]) + " " + Num(c[2]);
}

}  // namespace

const std::vector<std::string>& VictimPartNames() {
  static const std::vector<std::string> kParts = {
      "head",           "chest",           "pelvis",     "upper_arm_left", "upper_arm_right",
      "lower_arm_left", "lower_arm_right", "hand_left",  "hand_right",     "thigh_left",
      "thigh_right",    "calf_left",       "calf_right", "foot_left",      "foot_right"};
  return kParts;
}

const std::vector<std::string>& VictimPostures() {
  static const std::vector<std::string> kPostures = {
      "standing", "sitting", "kneeling", "lying_back", "lying_front", "lying_side", "buried"};
  return kPostures;
}

Body MakeVictim(MjcfDocument& doc, const std::string& id, Rng& rng, const AssetOptions& options) {
  const std::string posture =
      options.variant.empty() ? rng.Pick(VictimPostures()) : options.variant;
  bool known = false;
  for (const auto& p : VictimPostures()) known = known || p == posture;
  if (!known) throw std::invalid_argument("victim '" + id + "': unknown posture '" + posture + "'");
  const double drawn_h = rng.Uniform(1.5, 1.95);
  const double H = internal::Param(options.params, "height_m", drawn_h);
  if (!(H >= 1.5 && H <= 1.95)) {
    throw std::invalid_argument("victim '" + id + "': height_m " + std::to_string(H) +
                                " outside [1.5, 1.95]");
  }
  const double build = rng.Uniform(0.85, 1.2);  // girth
  const std::string name = "victim:" + id;
  const std::string prefix = internal::AssetPrefix("victim", id);
  auto part = [&](const std::string& p) { return name + "/" + p; };

  // Appearance: face, clothes.
  FaceStyle face = RandomFaceStyle(rng);
  const Eigen::Vector4d skin = Rgba(face.skin[0], face.skin[1], face.skin[2]);
  const Eigen::Vector4d shirt = internal::PickColour(rng, kShirts);
  const Eigen::Vector4d trousers = internal::PickColour(rng, kTrousers);
  const Eigen::Vector4d shoes = internal::PickColour(rng, kShoes);
  const bool long_sleeves = rng.Bernoulli(0.6);
  const bool shorts = rng.Bernoulli(0.12);
  const bool gloves = rng.Bernoulli(0.2);
  const Eigen::Vector4d glove_col = internal::PickColour(rng, kGloves);
  const double pattern = rng.Uniform();
  const double pattern_scale = rng.Uniform(6, 14);
  const Eigen::Vector4d shirt2 = internal::PickColour(rng, kShirts);
  std::string shirt_mat = Finish(doc, "cloth");
  std::optional<Eigen::Vector4d> shirt_rgba = shirt;
  if (pattern < 0.35) {  // plaid or speckled cloth: MuJoCo builtin textures, no file
    Texture t;
    t.name = prefix + "_shirt";
    t.type = "2d";
    t.builtin = pattern < 0.2 ? "checker" : "flat";
    t.rgb1 = shirt.head<3>();
    t.rgb2 = shirt2.head<3>();
    t.width = t.height = 32;
    if (t.builtin == "flat") {
      t.extra = {{"mark", "random"},
                 {"random", "0.3"},
                 {"markrgb", MarkRgb(internal::Shade(shirt2, 0.8))}};
    }
    doc.textures.push_back(t);
    Material m;
    m.name = t.name;
    m.texture = t.name;
    m.texuniform = true;
    m.texrepeat = {pattern_scale, pattern_scale};
    m.specular = 0.05;
    m.shininess = 0.05;
    doc.materials.push_back(m);
    shirt_mat = m.name;
    shirt_rgba.reset();
  }
  const std::string cloth = Finish(doc, "cloth");
  const std::string skin_mat = Finish(doc, "skin");

  // Proportions (fractions of the height H, after anthropometric tables).
  const double thigh_len = 0.255 * H, calf_len = 0.255 * H;
  const double upper_len = 0.19 * H, fore_len = 0.15 * H, hand_len = 0.09 * H;
  const double r_thigh = 0.036 * H * build, r_calf = 0.028 * H * build;
  const double r_upper = 0.022 * H * build, r_fore = 0.019 * H * build, r_hand = 0.02 * H;
  const double chest_half_w = 0.09 * H * build, chest_half_d = 0.055 * H * build;
  const double pelvis_half_w = 0.085 * H * build, pelvis_half_d = 0.055 * H * build;
  const Vector3d head_shape(0.057, 0.045, 0.066);  // head radii per metre of height
  const Vector3d head_r = head_shape * H;

  Rng pose_rng(rng.NextU64());
  const PostureAngles pa = Posture(posture, pose_rng);
  const Quaterniond R = pa.root;
  const Quaterniond R_spine(Eigen::AngleAxisd(pa.spine_flex * kDeg, Vector3d::UnitY()));
  // Points are computed in the upright frame (pelvis centre at the origin) and rotated by R.
  auto W = [&](const Vector3d& p) -> Vector3d { return R * p; };
  const Vector3d up = R_spine * Vector3d::UnitZ();
  const Vector3d lat = R_spine * Vector3d::UnitY();

  Body body;
  body.name = name;
  const Eigen::Vector4d sleeve = long_sleeves ? (shirt_rgba ? *shirt_rgba : shirt) : skin;
  auto add = [&](Geom g) { body.geoms.push_back(std::move(g)); };

  // Pelvis and chest boxes along the spine, with a neck and shoulders.
  const Vector3d pelvis_c = Vector3d::Zero();
  const Vector3d chest_c = up * (0.16 * H);
  const Vector3d shoulder_mid = up * (0.27 * H);
  const Quaterniond R_torso = R * R_spine;
  add(Prim(part("pelvis"), "box", {pelvis_half_d, pelvis_half_w, 0.055 * H}, W(pelvis_c), R_torso,
           trousers, cloth));
  {
    Geom g = Prim(part("chest"), "box", {chest_half_d, chest_half_w, 0.115 * H}, W(chest_c),
                  R_torso, shirt, shirt_mat);
    if (!shirt_rgba) g.rgba.reset();
    add(g);
    const Vector3d shoulder_lift = shoulder_mid - up * (0.02 * H);
    Geom s = Segment(name + "/shoulders/chest", W(shoulder_lift - lat * (chest_half_w - 0.02)),
                     W(shoulder_lift + lat * (chest_half_w - 0.02)), chest_half_d * 0.9, shirt,
                     shirt_mat);
    if (!shirt_rgba) s.rgba.reset();
    add(s);
    const Vector3d waist_a = W(up * (0.03 * H)), waist_b = W(up * (0.1 * H));
    Geom waist = Segment(name + "/waist/chest", waist_a, waist_b,
                         std::min(chest_half_d, pelvis_half_w) * 0.95, shirt, shirt_mat);
    if (!shirt_rgba) waist.rgba.reset();
    add(waist);
  }
  const Vector3d neck_a = shoulder_mid, neck_b = shoulder_mid + up * (0.05 * H);
  add(Segment(name + "/neck/chest", W(neck_a), W(neck_b), 0.026 * H, skin, skin_mat));

  // Head: its own body at the head centre; +x is where the face looks.
  {
    const Vector3d head_c = neck_b + up * (0.062 * H);
    Quaterniond R_head = R_torso;
    if (pa.head_level) R_head = Quaterniond::Identity();
    R_head = R_head *
             Quaterniond(Eigen::AngleAxisd(options.head_yaw_deg * kDeg, Vector3d::UnitZ())) *
             Quaterniond(Eigen::AngleAxisd(-(options.head_pitch_deg + pa.head_pitch) * kDeg,
                                           Vector3d::UnitY()));
    Body head;
    head.name = prefix + "_head_frame";  // no ':' so it is not a labelled instance itself
    head.pos = W(head_c);
    head.quat = R_head.normalized();
    const std::string tex =
        AddTexturedMaterial(doc, prefix + "_face", PaintFaceTexture(face), 0.15, 0.2);
    // Head radii are proportional to the height, so victims share one OBJ (the head of a
    // 1.75 m person) per nose size, in steps of 0.05, scaled uniformly by the mesh's scale
    // attribute (uniform, so that MuJoCo's vertex normals stay right).
    const int nose_step = static_cast<int>(std::lround(face.nose_length * 20));
    const TriMesh unit = HeadMesh(head_shape * 1.75, nose_step / 20.0);
    const std::string file = "assets/head_nose" + std::to_string(nose_step) + ".obj";
    doc.AddFile(file, unit.ToObj());
    Mesh head_mesh;
    head_mesh.name = prefix + "_head";
    head_mesh.file = file;
    head_mesh.scale = Vector3d::Constant(H / 1.75);
    for (const Vector3d& v : unit.positions) head_mesh.vertices.push_back(v * (H / 1.75));
    doc.meshes.push_back(head_mesh);
    const std::string mesh = head_mesh.name;
    Geom g;
    g.name = part("head");
    g.type = "mesh";
    g.mesh = mesh;
    g.material = tex;
    head.geoms.push_back(g);
    // Headwear geometry: a cap's visor or a helmet's dome and brim.
    const Eigen::Vector4d hw =
        Rgba(face.headwear_colour[0], face.headwear_colour[1], face.headwear_colour[2]);
    if (face.headwear == 1) {
      head.geoms.push_back(Prim(
          name + "/visor/head", "box", {0.035 * H / 1.75, 0.06 * H / 1.75, 0.004},
          Vector3d(head_r.x() * 0.95, 0, head_r.z() * 0.5),
          Quaterniond(Eigen::AngleAxisd(-0.2, Vector3d::UnitY())), hw, Finish(doc, "plastic")));
    } else if (face.headwear == 2) {
      head.geoms.push_back(Prim(name + "/helmet/head", "ellipsoid",
                                {head_r.x() * 1.1, head_r.y() * 1.18, head_r.z() * 0.7},
                                Vector3d(-0.005, 0, head_r.z() * 0.5), Quaterniond::Identity(), hw,
                                Finish(doc, "plastic")));
      head.geoms.push_back(Prim(name + "/brim/head", "cylinder", {head_r.x() * 1.18, 0.004},
                                Vector3d(0.005, 0, head_r.z() * 0.42), Quaterniond::Identity(), hw,
                                Finish(doc, "plastic")));
    }
    body.children.push_back(head);
  }

  // Arms.
  for (int s : {1, -1}) {
    const std::string side = s > 0 ? "left" : "right";
    const LimbAngles& a = s > 0 ? pa.arm_left : pa.arm_right;
    const Vector3d shoulder =
        shoulder_mid + lat * (s * (chest_half_w + r_upper * 0.6)) - up * (0.01 * H);
    const Vector3d elbow = shoulder + R_spine * LimbDir(a.upper_flex, a.upper_abd, s) * upper_len;
    const Vector3d wrist = elbow + R_spine * LimbDir(a.lower_flex, a.lower_abd, s) * fore_len;
    const Vector3d hand_end =
        wrist + R_spine * LimbDir(a.lower_flex, a.lower_abd, s) * (hand_len - r_hand);
    add(Segment(part("upper_arm_" + side), W(shoulder), W(elbow), r_upper, sleeve,
                long_sleeves ? shirt_mat : skin_mat));
    if (!shirt_rgba && long_sleeves) body.geoms.back().rgba.reset();
    add(Segment(part("lower_arm_" + side), W(elbow), W(wrist), r_fore, long_sleeves ? sleeve : skin,
                long_sleeves ? shirt_mat : skin_mat));
    if (!shirt_rgba && long_sleeves) body.geoms.back().rgba.reset();
    add(Segment(part("hand_" + side), W(wrist), W(hand_end), r_hand, gloves ? glove_col : skin,
                gloves ? cloth : skin_mat));
  }
  // Legs.
  for (int s : {1, -1}) {
    const std::string side = s > 0 ? "left" : "right";
    const LegAngles& l = s > 0 ? pa.leg_left : pa.leg_right;
    const Vector3d hip = lat * (s * (pelvis_half_w - r_thigh * 0.9)) - up * (0.03 * H);
    const Vector3d knee = hip + LimbDir(l.thigh_flex, l.thigh_abd, s) * thigh_len;
    const Vector3d ankle = knee + LimbDir(l.calf_flex, l.thigh_abd * 0.5, s) * calf_len;
    const Vector3d foot_dir = LimbDir(l.foot_flex, 0, s);
    const Vector3d toe = ankle + foot_dir * (0.12 * H);
    const Vector3d heel = ankle - foot_dir * (0.015 * H);
    add(Segment(part("thigh_" + side), W(hip), W(knee), r_thigh, trousers, cloth));
    add(Segment(part("calf_" + side), W(knee), W(ankle), r_calf, shorts ? skin : trousers,
                shorts ? skin_mat : cloth));
    add(Segment(part("foot_" + side), W(heel), W(toe), 0.024 * H, shoes, Finish(doc, "plastic")));
  }

  internal::GroundAndCentre(body, doc);

  // Buried: a labelled rubble cover over the torso and legs, leaving the head and the
  // forward arm out.
  if (posture == "buried") {
    const Aabb b = body.Bounds(&doc);
    Aabb head_box;
    for (const Body& c : body.children) head_box.Extend(c.Bounds(&doc));
    Body cover;
    cover.name = "rubble:" + id + "_cover";
    const double x_end = head_box.lo.x() - 0.06;  // rubble stops short of the head
    const double x0 = b.lo.x() - 0.05;
    const int n = 9 + static_cast<int>(rng.UniformInt(0, 4));
    const std::vector<Vector3d> greys = {
        {0.55, 0.53, 0.5}, {0.45, 0.43, 0.4}, {0.62, 0.58, 0.52}, {0.4, 0.36, 0.32}};
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) / n;
      const double cx = x0 + t * (x_end - x0);
      const double v[7] = {rng.Uniform(0.1, 0.2),   rng.Uniform(0.15, 0.32),
                           rng.Uniform(0.05, 0.12), rng.Uniform(-0.12, 0.12),
                           rng.Uniform(0.12, 0.22), rng.Uniform(-0.6, 0.6),
                           rng.Uniform(-0.3, 0.3)};
      const double hx = v[0], hy = v[1], hz = v[2];
      const double cy = v[3] - (i % 2 ? 0.1 : -0.1), cz = v[4], yaw = v[5], tilt = v[6];
      const Eigen::Vector4d col = internal::PickColour(rng, greys);
      cover.geoms.push_back(
          Prim("", "box", {hx, hy, hz}, Vector3d(cx, cy, cz),
               internal::Yaw(yaw) * Quaterniond(Eigen::AngleAxisd(tilt, Vector3d::UnitX())), col,
               Finish(doc, "matte")));
    }
    // Keep every chunk clear of the head and above the floor.
    for (Geom& g : cover.geoms) {
      Body one;
      one.geoms = {g};
      const Aabb gb = one.Bounds();
      if (gb.hi.x() > x_end) g.pos.x() -= gb.hi.x() - x_end;
      if (gb.lo.z() < 0) g.pos.z() -= gb.lo.z();
    }
    body.children.push_back(cover);
    internal::GroundAndCentre(body, doc);
  }
  return body;
}

}  // namespace mjr::scenes
