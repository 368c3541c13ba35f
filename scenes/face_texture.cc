#include "scenes/face_texture.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mjr::scenes {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Skin tones from Fitzpatrick type I (pale) to VI (deep brown), RGB.
const std::vector<cv::Vec3d> kSkinTones = {
    {0.96, 0.84, 0.76}, {0.92, 0.75, 0.63}, {0.82, 0.62, 0.48},
    {0.68, 0.48, 0.33}, {0.50, 0.33, 0.22}, {0.30, 0.20, 0.14},
};
// Hair colours: black, dark brown, brown, auburn, blond, grey, white.
const std::vector<cv::Vec3d> kHairColours = {
    {0.05, 0.04, 0.04}, {0.15, 0.09, 0.05}, {0.32, 0.2, 0.1},   {0.45, 0.18, 0.08},
    {0.78, 0.64, 0.38}, {0.55, 0.55, 0.55}, {0.85, 0.85, 0.82},
};
// Helmet and cap colours: safety yellow, orange, white, red, blue, green, black.
const std::vector<cv::Vec3d> kHeadwearColours = {
    {0.95, 0.8, 0.1},  {0.95, 0.45, 0.08}, {0.92, 0.92, 0.9},  {0.75, 0.1, 0.1},
    {0.15, 0.25, 0.6}, {0.2, 0.4, 0.2},    {0.08, 0.08, 0.08},
};

cv::Vec3d Lerp(const cv::Vec3d& a, const cv::Vec3d& b, double t) { return a * (1 - t) + b * t; }

// RGB in [0, 1] to an OpenCV BGR scalar in [0, 255].
cv::Scalar Bgr(const cv::Vec3d& rgb) {
  return cv::Scalar(255 * std::clamp(rgb[2], 0.0, 1.0), 255 * std::clamp(rgb[1], 0.0, 1.0),
                    255 * std::clamp(rgb[0], 0.0, 1.0));
}

// Draws on an equirectangular head map given in degrees (azimuth, elevation).
class HeadCanvas {
 public:
  HeadCanvas(int w, int h) : img(h, w, CV_8UC3), w_(w), h_(h) {}
  cv::Mat img;

  cv::Point2d Px(double az_deg, double el_deg) const {
    return {(az_deg + 180.0) / 360.0 * w_, (90.0 - el_deg) / 180.0 * h_};
  }
  double PxPerDeg() const { return w_ / 360.0; }
  // Points of an ellipse centred at (az, el) with half sizes in degrees on the sphere:
  // the azimuth half-size is widened by 1 / cos(el) so the shape is round on the head.
  std::vector<cv::Point> Ellipse(double az, double el, double a, double b, double rot_deg = 0,
                                 int n = 36) const {
    std::vector<cv::Point> pts;
    const double c = std::cos(rot_deg * kDeg), s = std::sin(rot_deg * kDeg);
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * i / n;
      const double x = a * std::cos(t), y = b * std::sin(t);
      const double e = el + s * x + c * y;
      const double z = az + (c * x - s * y) / std::max(0.2, std::cos(e * kDeg));
      pts.push_back(Fixed(Px(z, e)));
    }
    return pts;
  }
  void FillEllipse(double az, double el, double a, double b, const cv::Vec3d& rgb, double rot = 0) {
    Fill(Ellipse(az, el, a, b, rot), rgb);
  }
  void Fill(const std::vector<cv::Point>& pts, const cv::Vec3d& rgb) {
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, Bgr(rgb), cv::LINE_AA, kShift);
  }
  // Blends a filled polygon over the image with opacity alpha.
  void Blend(const std::vector<cv::Point>& pts, const cv::Vec3d& rgb, double alpha) {
    cv::Mat layer = img.clone();
    cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{pts}, Bgr(rgb), cv::LINE_AA, kShift);
    cv::addWeighted(layer, alpha, img, 1 - alpha, 0, img);
  }
  // Polyline through (az, el) points, thickness in degrees.
  void Line(const std::vector<cv::Point2d>& deg_pts, const cv::Vec3d& rgb, double thick_deg) {
    std::vector<cv::Point> pts;
    for (const auto& p : deg_pts) pts.push_back(Fixed(Px(p.x, p.y)));
    cv::polylines(img, std::vector<std::vector<cv::Point>>{pts}, false, Bgr(rgb),
                  std::max(1, static_cast<int>(std::lround(thick_deg * PxPerDeg()))), cv::LINE_AA,
                  kShift);
  }

 private:
  static constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
  static cv::Point Fixed(const cv::Point2d& p) {
    return {static_cast<int>(std::lround(p.x * (1 << kShift))),
            static_cast<int>(std::lround(p.y * (1 << kShift)))};
  }
  int w_, h_;
};

// Elevation (degrees) of the hairline at azimuth az: high on the forehead, low at the
// back; `length` 0 (short) .. 1 (long, to the shoulders).
double HairlineEl(double az, double length, double forehead_el) {
  const double a = std::abs(az);
  if (a < 55) return forehead_el;
  if (a < 100) {  // down to just above the ears
    const double t = (a - 55) / 45;
    return forehead_el + t * (18 - forehead_el);
  }
  const double t = std::min(1.0, (a - 100) / 50);
  const double back = -10 - 45 * length;
  return 18 + t * (back - 18);
}

}  // namespace

cv::Mat SmoothNoise(Rng& rng, int width, int height, int cell_px) {
  const int gw = std::max(2, width / std::max(1, cell_px) + 1);
  const int gh = std::max(2, height / std::max(1, cell_px) + 1);
  cv::Mat grid(gh, gw, CV_32FC1);
  for (int r = 0; r < gh; ++r)
    for (int c = 0; c < gw; ++c) grid.at<float>(r, c) = static_cast<float>(rng.Uniform(-1, 1));
  cv::Mat out;
  cv::resize(grid, out, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
  cv::min(out, 1.0, out);
  cv::max(out, -1.0, out);
  return out;
}

FaceStyle RandomFaceStyle(Rng& rng) {
  FaceStyle s;
  // Skin: anywhere along the Fitzpatrick scale, slightly jittered in warmth.
  const double t = rng.Uniform(0, kSkinTones.size() - 1.0);
  const int i = std::min(static_cast<int>(t), static_cast<int>(kSkinTones.size()) - 2);
  s.skin = Lerp(kSkinTones[i], kSkinTones[i + 1], t - i);
  const cv::Vec3d warmth{rng.Uniform(0.95, 1.05), rng.Uniform(0.95, 1.03), rng.Uniform(0.92, 1.04)};
  s.skin = s.skin.mul(warmth);
  // Hair: darker shades are the most common; grey and white mostly with beards/bald.
  const double hr = rng.Uniform();
  const int hair = hr < 0.35   ? 0
                   : hr < 0.6  ? 1
                   : hr < 0.75 ? 2
                   : hr < 0.8  ? 3
                   : hr < 0.9  ? 4
                   : hr < 0.96 ? 5
                               : 6;
  s.hair = kHairColours[hair] * rng.Uniform(0.85, 1.1);
  s.iris = rng.Pick(std::vector<cv::Vec3d>{
      {0.25, 0.15, 0.08}, {0.12, 0.08, 0.05}, {0.3, 0.45, 0.6}, {0.35, 0.45, 0.3}});
  s.lips = Lerp(s.skin, cv::Vec3d(0.6, 0.25, 0.28), rng.Uniform(0.25, 0.55));
  const double hs = rng.Uniform();
  s.hair_style = hs < 0.08 ? 0 : hs < 0.45 ? 1 : hs < 0.7 ? 2 : hs < 0.9 ? 3 : 4;
  const double bd = rng.Uniform();
  s.beard = bd < 0.65 ? 0 : bd < 0.8 ? 1 : bd < 0.9 ? 2 : 3;
  s.glasses = rng.Bernoulli(0.2);
  const double hw = rng.Uniform();
  s.headwear = hw < 0.7 ? 0 : hw < 0.85 ? 1 : 2;
  s.headwear_colour = rng.Pick(kHeadwearColours);
  s.eye_height = rng.Uniform(2, 9);
  s.eye_spacing = rng.Uniform(16, 20);
  s.eye_size = rng.Uniform(0.85, 1.15);
  s.brow_thickness = rng.Uniform(0.7, 1.5);
  s.brow_tilt = rng.Uniform(-0.25, 0.25);
  s.nose_length = rng.Uniform(0.8, 1.25);
  s.nose_width = rng.Uniform(0.8, 1.3);
  s.mouth_width = rng.Uniform(0.8, 1.25);
  s.mouth_height = rng.Uniform(-33, -26);
  s.smile = rng.Uniform(-0.6, 0.8);
  // Dirt: most victims are dusty, some sooty, a few bleeding.
  s.dust = rng.Bernoulli(0.6) ? rng.Uniform(0.1, 0.8) : 0.0;
  s.soot = rng.Bernoulli(0.3) ? rng.Uniform(0.1, 0.7) : 0.0;
  s.blood = rng.Bernoulli(0.2) ? rng.Uniform(0.2, 1.0) : 0.0;
  s.detail_seed = rng.NextU64();
  return s;
}

cv::Mat PaintFaceTexture(const FaceStyle& st, int size) {
  if (size < 64) throw std::invalid_argument("face texture size " + std::to_string(size) + " < 64");
  const int W = 2 * size, H = size;
  HeadCanvas c(W, H);
  Rng rng(st.detail_seed);
  const double hair_len = st.hair_style == 3 ? 1.0 : st.hair_style == 2 ? 0.5 : 0.1;

  // Skin: base colour, low-frequency blotches, darker towards the sides and under the
  // jaw (shape cues), slightly rosy cheeks.
  {
    cv::Mat noise = SmoothNoise(rng, W, H, std::max(4, size / 16));
    for (int y = 0; y < H; ++y) {
      const double el = 90.0 - 180.0 * (y + 0.5) / H;
      for (int x = 0; x < W; ++x) {
        const double az = 360.0 * (x + 0.5) / W - 180.0;
        double shade = 1.0 + 0.04 * noise.at<float>(y, x);
        shade *= 1.0 - 0.12 * std::min(1.0, std::abs(az) / 90.0);
        if (el < -40) shade *= 1.0 - 0.3 * std::min(1.0, (-40 - el) / 30);
        cv::Vec3d col = st.skin * shade;
        const double dc = std::hypot((std::abs(az) - 28) / 12, (el + 12) / 9);
        if (dc < 1) col = Lerp(col, cv::Vec3d(col[0] * 1.06, col[1] * 0.92, col[2] * 0.92), 1 - dc);
        c.img.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(255 * col[2]),
                                              cv::saturate_cast<uchar>(255 * col[1]),
                                              cv::saturate_cast<uchar>(255 * col[0]));
      }
    }
  }

  // Ears: darker ovals at the sides.
  for (double s : {-1.0, 1.0}) c.FillEllipse(s * 90, -2, 7, 13, st.skin * 0.82);

  // Hair (or a shaved shadow) above the hairline.
  const double forehead_el = 40 + (st.hair_style == 4 ? 5 : 0);
  if (st.hair_style != 0) {
    std::vector<cv::Point> poly;
    for (int i = 0; i <= 72; ++i) {
      const double az = -180 + 5.0 * i;
      const cv::Point2d p = c.Px(az, HairlineEl(az, hair_len, forehead_el));
      poly.emplace_back(static_cast<int>(p.x * 16), static_cast<int>(p.y * 16));
    }
    poly.emplace_back(W * 16, 0);
    poly.emplace_back(0, 0);
    const cv::Vec3d hair_col = st.hair_style == 4 ? Lerp(st.skin, st.hair, 0.45) : st.hair;
    cv::fillPoly(c.img, std::vector<std::vector<cv::Point>>{poly}, Bgr(hair_col), cv::LINE_AA, 4);
    // Fringe or side parting for medium and long hair.
    if (st.hair_style == 2 || st.hair_style == 3) {
      const double part_az = rng.Uniform(-15, 15);
      const double part_rot = rng.Uniform(-8, 8);
      c.FillEllipse(part_az, forehead_el + 2, 38, 7, st.hair, part_rot);
    }
    // Strands: darker streaks.
    for (int k = 0; k < 60; ++k) {
      const double az = rng.Uniform(-180, 180);
      const double el0 = HairlineEl(az, hair_len, forehead_el);
      if (el0 > 85) continue;
      const double el1 = rng.Uniform(el0 + 2, 88);
      const double drift = rng.Uniform(-6, 6);
      c.Line({{az, el0 + 1}, {az + drift, el1}}, hair_col * 0.75, 0.8);
    }
  }

  // Headwear painted over the top of the head.
  if (st.headwear != 0) {
    const double brim = st.headwear == 2 ? 30 : 35;
    std::vector<cv::Point> poly;
    for (int i = 0; i <= 72; ++i) {
      const cv::Point2d p =
          c.Px(-180 + 5.0 * i,
               brim - (st.headwear == 2 ? 6 : 2) * std::cos((-180 + 5.0 * i) * kDeg + M_PI));
      poly.emplace_back(static_cast<int>(p.x * 16), static_cast<int>(p.y * 16));
    }
    poly.emplace_back(W * 16, 0);
    poly.emplace_back(0, 0);
    cv::fillPoly(c.img, std::vector<std::vector<cv::Point>>{poly}, Bgr(st.headwear_colour),
                 cv::LINE_AA, 4);
    if (st.headwear == 2) {  // a ridge over the helmet
      c.Line({{0, brim + 8}, {0, 89}}, st.headwear_colour * 0.8, 4);
      c.Line({{180, brim - 5}, {180, 89}}, st.headwear_colour * 0.8, 4);
    } else {  // a logo on the cap's front
      c.FillEllipse(0, brim + 12, 7, 5, Lerp(st.headwear_colour, cv::Vec3d(1, 1, 1), 0.7));
    }
  }

  // Eye sockets: soft darker areas around the eyes (the strongest cue a face detector uses).
  const double eh = st.eye_height, es = st.eye_spacing, ez = st.eye_size;
  for (double s : {-1.0, 1.0}) {
    c.Blend(c.Ellipse(s * es, eh + 1, 12 * ez, 8 * ez), st.skin * 0.5, 0.5);
  }
  c.Blend(c.Ellipse(0, eh + 6, es + 10, 4), st.skin * 0.7, 0.35);  // brow shadow band
  // Eyes: sclera, iris, pupil, upper lid line and lashes.
  for (double s : {-1.0, 1.0}) {
    const double az = s * es;
    c.FillEllipse(az, eh, 7.5 * ez, 3.3 * ez, cv::Vec3d(0.9, 0.88, 0.84));
    c.FillEllipse(az + s * 0.3, eh, 3.3 * ez, 3.2 * ez, st.iris);
    c.FillEllipse(az + s * 0.3, eh, 1.5 * ez, 1.5 * ez, cv::Vec3d(0.03, 0.03, 0.03));
    c.Line({{az - 8 * ez, eh},
            {az - 4 * ez, eh + 3.4 * ez},
            {az + 4 * ez, eh + 3.6 * ez},
            {az + 8 * ez, eh + 0.5}},
           st.hair * 0.4, 1.4);
  }
  // Brows.
  const cv::Vec3d brow_col = st.hair_style == 0 && st.hair[0] > 0.5 ? st.skin * 0.5 : st.hair * 0.9;
  for (double s : {-1.0, 1.0}) {
    const double az = s * es;
    const double lift = st.brow_tilt * 6;
    c.Line({{az - s * 9, eh + 7.5}, {az, eh + 9.5}, {az + s * 9.5, eh + 8 + lift}}, brow_col,
           2.0 * st.brow_thickness);
  }
  // Nose: shaded sides, a highlight on the ridge, nostrils.
  {
    const double nl = st.nose_length, nw = st.nose_width;
    const double tip = eh - 15 * nl;
    c.Blend(c.Ellipse(0, (eh + tip) / 2 - 1, 6 * nw, (eh - tip) / 2 + 2), st.skin * 0.75, 0.35);
    c.Blend(c.Ellipse(0, (eh + tip) / 2, 2 * nw, (eh - tip) / 2), st.skin * 1.15, 0.5);
    for (double s : {-1.0, 1.0})
      c.FillEllipse(s * 2.6 * nw, tip - 1.5, 1.6 * nw, 1.0, st.skin * 0.35);
    c.Line({{-4.5 * nw, tip - 0.5}, {0, tip - 2.6}, {4.5 * nw, tip - 0.5}}, st.skin * 0.6, 0.8);
  }
  // Mouth: lips and the line between them, curved by `smile`.
  {
    const double mw = 12 * st.mouth_width, mh = st.mouth_height, sm = st.smile * 2.5;
    std::vector<cv::Point2d> line;
    for (int i = 0; i <= 10; ++i) {
      const double t = -1 + 0.2 * i;
      line.push_back({t * mw, mh + sm * (t * t)});
    }
    c.FillEllipse(0, mh + 1.2, mw * 0.95, 2.0, st.lips * 0.92);
    c.FillEllipse(0, mh - 1.6, mw * 0.85, 2.6, st.lips);
    c.Line(line, st.lips * 0.35, 1.2);
    c.Blend(c.Ellipse(0, mh - 8, 6, 3), st.skin * 0.8, 0.3);  // shadow under the lower lip
  }
  // Beards.
  if (st.beard != 0) {
    const cv::Vec3d bc = st.hair * 0.95;
    if (st.beard == 2 || st.beard == 3) {
      std::vector<cv::Point2d> m = {{-10 * st.mouth_width, st.mouth_height + 1},
                                    {0, st.mouth_height + 4.5},
                                    {10 * st.mouth_width, st.mouth_height + 1}};
      c.Line(m, bc, 3.2);
    }
    if (st.beard == 3) {
      std::vector<cv::Point> poly;
      auto add = [&](double az, double el) {
        const cv::Point2d p = c.Px(az, el);
        poly.emplace_back(static_cast<int>(p.x * 16), static_cast<int>(p.y * 16));
      };
      add(-85, 5);
      add(-70, -22);
      add(-45, -34);
      add(-16, st.mouth_height - 2);
      add(0, st.mouth_height - 5);
      add(16, st.mouth_height - 2);
      add(45, -34);
      add(70, -22);
      add(85, 5);
      add(80, -45);
      add(40, -62);
      add(0, -66);
      add(-40, -62);
      add(-80, -45);
      cv::Mat layer = c.img.clone();
      cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{poly}, Bgr(bc), cv::LINE_AA, 4);
      cv::addWeighted(layer, 0.85, c.img, 0.15, 0, c.img);
      c.FillEllipse(0, st.mouth_height - 0.5, 8 * st.mouth_width, 2.2, st.lips * 0.8);
    }
    if (st.beard == 1) {  // stubble: fine dark speckles over the jaw
      for (int k = 0; k < 700; ++k) {
        const double az = rng.Uniform(-75, 75);
        const double el = rng.Uniform(-65, -18);
        if (std::abs(az) < 12 && el > st.mouth_height - 4 && el < st.mouth_height + 3) continue;
        const cv::Point2d p = c.Px(az, el);
        cv::circle(c.img, cv::Point(static_cast<int>(p.x), static_cast<int>(p.y)), 0,
                   Bgr(Lerp(st.skin, st.hair, 0.6)), -1);
      }
    }
  }
  // Glasses: rims, bridge, arms to the ears.
  if (st.glasses) {
    const double grey = rng.Uniform(0, 0.25);
    const cv::Vec3d gc = cv::Vec3d(0.05, 0.05, 0.06) + cv::Vec3d::all(grey);
    for (double s : {-1.0, 1.0}) {
      const auto pts = c.Ellipse(s * es, eh - 0.3, 8 * ez, 5.2 * ez);
      cv::polylines(c.img, std::vector<std::vector<cv::Point>>{pts}, true, Bgr(gc),
                    std::max(1, static_cast<int>(c.PxPerDeg() * 1.2)), cv::LINE_AA, 4);
      c.Line({{s * (es + 8 * ez), eh + 1}, {s * 88, eh + 1}}, gc, 1.2);
    }
    c.Line({{-(es - 8 * ez), eh + 1}, {0, eh + 2}, {es - 8 * ez, eh + 1}}, gc, 1.2);
  }
  // Dirt: dust speckles, soot smudges, blood.
  if (st.dust > 0) {
    const int n = static_cast<int>(4000 * st.dust);
    for (int k = 0; k < n; ++k) {
      const int px = static_cast<int>(rng.Uniform(0, W));
      const int py = static_cast<int>(rng.Uniform(0, H));
      const double g = rng.Uniform(0.55, 0.8);
      const int radius = rng.Bernoulli(0.2) ? 1 : 0;
      cv::circle(c.img, cv::Point(px, py), radius, Bgr(cv::Vec3d(g, g * 0.97, g * 0.9)), -1);
    }
  }
  if (st.soot > 0) {
    const int n = 1 + static_cast<int>(6 * st.soot);
    for (int k = 0; k < n; ++k) {
      const double v[6] = {rng.Uniform(-70, 70), rng.Uniform(-50, 30), rng.Uniform(5, 15),
                           rng.Uniform(3, 9),    rng.Uniform(-40, 40), rng.Uniform(0.3, 0.6)};
      c.Blend(c.Ellipse(v[0], v[1], v[2], v[3], v[4]), cv::Vec3d(0.08, 0.07, 0.06),
              v[5] * st.soot + 0.15);
    }
  }
  if (st.blood > 0) {
    const int n = 1 + static_cast<int>(3 * st.blood);
    for (int k = 0; k < n; ++k) {
      const double v[6] = {rng.Uniform(-60, 60), rng.Uniform(-20, 35), rng.Uniform(2, 5),
                           rng.Uniform(1.5, 3),  rng.Uniform(-3, 3),   rng.Uniform(6, 22)};
      c.FillEllipse(v[0], v[1], v[2], v[3], cv::Vec3d(0.45, 0.03, 0.03));
      c.Line({{v[0], v[1]}, {v[0] + v[4], v[1] - v[5]}}, cv::Vec3d(0.5, 0.04, 0.04), 1.0);
    }
  }
  // A slight blur so features read like skin at a distance, not like clip art.
  cv::GaussianBlur(c.img, c.img, cv::Size(3, 3), 0.6);
  return c.img;
}

}  // namespace mjr::scenes
