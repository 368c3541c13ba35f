#pragma once
// Helpers shared by the procedural asset builders (not public API).

#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

#include "common/random.h"
#include "scenes/mjcf.h"

namespace mjr::scenes::internal {

/// Finishes shared by all assets: "matte", "cloth", "skin", "plastic", "metal", "glass",
/// "wood". Adds the material once (white; geoms give their colour by rgba) and returns its
/// name, "mjr_<finish>".
std::string Finish(MjcfDocument& doc, const std::string& finish);

/// Opaque RGBA from RGB in [0, 1].
Eigen::Vector4d Rgba(double r, double g, double b, double a = 1.0);
/// An RGB colour scaled by `f` (clamped to [0, 1]), opaque.
Eigen::Vector4d Shade(const Eigen::Vector4d& c, double f);
/// A colour picked from `palette` and jittered in brightness by +-`jitter`.
Eigen::Vector4d PickColour(Rng& rng, const std::vector<Eigen::Vector3d>& palette,
                           double jitter = 0.08);

/// A capsule (or cylinder, by `type`) of radius r_m between points a and b.
Geom Segment(const std::string& name, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             double r_m, const Eigen::Vector4d& rgba, const std::string& material,
             const std::string& type = "capsule");
/// A box (or other primitive by `type`) with half sizes `half`, at pos with rotation quat.
Geom Prim(const std::string& name, const std::string& type, const std::vector<double>& size,
          const Eigen::Vector3d& pos, const Eigen::Quaterniond& quat, const Eigen::Vector4d& rgba,
          const std::string& material);
/// Rotation about z by `yaw_rad`.
Eigen::Quaterniond Yaw(double yaw_rad);
/// Rotation taking +z to `dir` (unit), the shortest way.
Eigen::Quaterniond ZTo(const Eigen::Vector3d& dir);

/// Translates the contents of `body` (geoms, sites, cameras, lights, child bodies) by `d`
/// in the body's own frame.
void ShiftContents(Body& body, const Eigen::Vector3d& d);
/// Moves the contents of `body` so that the lowest point of its bounds is at z = 0 and its
/// footprint is centred on x = y = 0 (body pos/quat are left unchanged and must be zero).
void GroundAndCentre(Body& body, const MjcfDocument& doc);

/// A name safe for asset names and file names: "<kind>_<id>" with characters other than
/// letters, digits, '_' and '-' replaced by '_'.
std::string AssetPrefix(const std::string& kind, const std::string& id);

/// A double from options.params, or the random draw `fallback` when absent.
double Param(const std::map<std::string, double>& params, const std::string& key, double fallback);

}  // namespace mjr::scenes::internal
