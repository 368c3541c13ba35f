#pragma once
// Face textures painted by code: the appearance of one victim's head and its drawing.
//
// The texture is an equirectangular map of the head, twice as wide as high: column u covers
// azimuth (u / width) * 360 - 180 degrees about the head's z axis (0 = the face, +x; the
// victim's left, +y, is at larger azimuth), row v covers elevation 90 - (v / height) * 180
// degrees. MakeUvEllipsoid() in scenes/mesh_builder.h writes matching UVs.

#include <opencv2/core.hpp>

#include <string>

#include "common/random.h"

namespace mjr::scenes {

/// Colours are RGB in [0, 1].
struct FaceStyle {
  cv::Vec3d skin{0.8, 0.6, 0.5};
  cv::Vec3d hair{0.15, 0.1, 0.05};
  cv::Vec3d iris{0.3, 0.2, 0.1};
  cv::Vec3d lips{0.65, 0.35, 0.35};
  int hair_style = 0;  ///< 0 bald, 1 short, 2 medium, 3 long, 4 shaved
  int beard = 0;       ///< 0 none, 1 stubble, 2 moustache, 3 full
  bool glasses = false;
  int headwear = 0;  ///< 0 none, 1 cap, 2 helmet (painted over the hair; the
                     ///< victim adds a visor or brim geom)
  cv::Vec3d headwear_colour{0.9, 0.8, 0.1};
  double eye_height = 0.0;      ///< eye line, degrees of elevation (about -4..8)
  double eye_spacing = 15.0;    ///< half distance between the eyes, degrees of azimuth
  double eye_size = 1.0;        ///< scale of the eyes
  double brow_thickness = 1.0;  ///< scale
  double brow_tilt = 0.0;       ///< radians, positive raises the outer ends
  double nose_length = 1.0;     ///< scale
  double nose_width = 1.0;      ///< scale
  double mouth_width = 1.0;     ///< scale
  double mouth_height = -30;    ///< mouth line, degrees of elevation
  double smile = 0.0;           ///< mouth curvature, -1 (frown) .. 1 (smile)
  double dust = 0.0;            ///< 0..1 grey dust speckle density
  double soot = 0.0;            ///< 0..1 dark soot smudges
  double blood = 0.0;           ///< 0..1 blood marks
  uint64_t detail_seed = 0;     ///< seeds the speckles, smudges and skin noise
};

/// Draws a random face style: skin tones across the human range (Fitzpatrick I-VI), hair,
/// beards, glasses, headwear and dirt with plausible frequencies.
FaceStyle RandomFaceStyle(Rng& rng);

/// Paints the head texture (CV_8UC3, channel order B, G, R as OpenCV writes PNGs),
/// 2 * `size` wide and `size` high (size >= 64). Deterministic for the same style.
cv::Mat PaintFaceTexture(const FaceStyle& style, int size = 256);

/// A CV_32FC1 image of smooth random values in [-1, 1] varying over cells of about
/// `cell_px` pixels, deterministic for `rng`'s state (skin and surface noise).
cv::Mat SmoothNoise(Rng& rng, int width, int height, int cell_px);

}  // namespace mjr::scenes
