#pragma once
// Ground-truth labels of one rendered frame, and the labeller that computes them.
//
// Naming convention (also in README.md): a body named "<class>:<id>" (e.g. "victim:3",
// "chair:office_2") is one labelled instance made of every geom in its subtree, except the
// subtrees of labelled bodies nested inside it. A named geom of an instance labels a part:
// the part is the geom's name, or the text after its last '/' ("victim:3/head" -> "head").
// Geoms of one instance with the same part name form one part.

#include <mujoco/mujoco.h>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/camera.h"
#include "sim/renderer.h"

namespace mjr {

/// Axis-aligned pixel box, COCO style: top-left corner (x, y), width w, height h.
struct PixelBox {
  int x = 0, y = 0, w = 0, h = 0;
  bool empty() const { return w <= 0 || h <= 0; }
  long area() const { return empty() ? 0 : static_cast<long>(w) * h; }
};

/// A pose as position + unit quaternion (w, x, y, z).
struct PoseRecord {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< metres
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// One labelled instance, or one part of it, in one frame (the labels.json fields).
struct ObjectLabel {
  std::string cls;                  ///< class: text before ':' in the body name
  int instance_id = 0;              ///< 1-based, stable for a model; value in instances.png
  std::string name;                 ///< body name, e.g. "victim:3"
  std::optional<std::string> part;  ///< part name, or none for the whole instance
  PixelBox bbox_visible;            ///< tight box of the visible pixels
  PixelBox bbox_full;               ///< amodal box (as if unoccluded), clipped to the image
  double visible_fraction = 0;      ///< visible pixels / pixels it covers when unoccluded
  double truncation = 0;            ///< share of the unclipped amodal box outside the image
  double distance_m = 0;            ///< camera centre to centre of the bounding volume
  long visible_pixels = 0;          ///< number of visible pixels
  long unoccluded_pixels = 0;       ///< pixels covered if nothing occluded it (in the image)
  PoseRecord pose_world;            ///< body pose (instances) or first geom's pose (parts), W
  PoseRecord pose_camera;           ///< the same pose in the camera frame C (OpenCV axes)
  /// For parts named "head": yaw of the face relative to the camera, degrees. 0 = facing
  /// the camera, positive = nose towards the image's left, +-180 = back of the head. The
  /// face direction is +x of the body holding the head geom (z up).
  std::optional<double> face_yaw_deg;
};

/// Labels of one frame.
struct FrameLabels {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  std::vector<ObjectLabel> objects;  ///< instances by id, each followed by its parts by name
  cv::Mat instance_ids;              ///< CV_16UC1 instance id per pixel, 0 = background
  int isolated_passes = 0;           ///< diagnostics: isolated id passes rendered
  long isolated_pixels = 0;          ///< diagnostics: pixels those passes covered
};

/// Options of the labeller.
struct LabelOptions {
  /// Also list objects that are behind the camera or have no visible pixel (fraction 0).
  bool include_hidden = false;
  /// Label every top-level body (child of the world) not otherwise labelled as class "body".
  bool label_top_level_bodies = false;
  /// When set, only the instances and parts for which it returns true are labelled
  /// (`part` is null for a whole instance). The others still hide what is behind them but
  /// are not listed and get no isolated pass, which saves time when only some classes
  /// matter (dataset generation).
  std::function<bool(const std::string& cls, const std::string* part)> wanted;
};

/// The labelled instances and parts of a model, found once from names.
class LabelIndex {
 public:
  struct Instance {
    int body_id = -1;
    std::string name, cls, id;
    int instance_id = 0;
    std::vector<int> geoms;
  };
  struct Part {
    int instance = -1;  ///< index into instances()
    std::string name;
    std::vector<int> geoms;
  };

  /// Builds the index. Throws std::invalid_argument if more than 65535 instances.
  static LabelIndex Build(const mjModel* m, bool label_top_level_bodies);

  const std::vector<Instance>& instances() const { return instances_; }
  const std::vector<Part>& parts() const { return parts_; }
  /// Instance index (into instances()) of a model geom, or -1.
  int geom_instance(int geom) const { return geom_instance_[geom]; }
  /// Part index (into parts()) of a model geom, or -1.
  int geom_part(int geom) const { return geom_part_[geom]; }
  /// Sample points on the surface of a geom in its own frame (empty for infinite planes).
  const std::vector<Eigen::Vector3d>& geom_points(int geom) const { return geom_points_[geom]; }
  /// Box (lo, hi) around geom_points() in the geom's frame; lo > hi when there are none.
  const std::pair<Eigen::Vector3d, Eigen::Vector3d>& geom_box(int geom) const {
    return geom_box_[geom];
  }

 private:
  std::vector<Instance> instances_;
  std::vector<Part> parts_;
  std::vector<int> geom_instance_, geom_part_;
  std::vector<std::vector<Eigen::Vector3d>> geom_points_;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> geom_box_;
};

/// Computes exact labels from a rendered frame. Occlusion comes from the geom-id image;
/// amodal masks from isolated id passes of the labelled geoms in view, batched so that
/// geoms whose projected boxes do not overlap share a pass.
class Labeller {
 public:
  Labeller(const mjModel* m, LabelOptions options);

  /// Labels `frame`, which must have been rendered by `renderer` with kRenderGeomIds from
  /// `d`; the renderer's isolated passes reuse that frame's scene and camera.
  FrameLabels Label(const mjData* d, const Frame& frame, Renderer& renderer) const;

  /// Where the geom ids must be rendered for the wanted items (LabelOptions::wanted) seen
  /// from `frame`'s camera (only its pose and intrinsics are used): `roi`, the union of
  /// their geoms' boxes projected, with a pixel of margin (the whole image when one
  /// crosses the camera plane; empty when none can be seen), and `max_depth_m`, the
  /// farthest camera depth of those boxes. Label() on a frame whose geom ids were rendered
  /// with Renderer::RenderGeomIds(f, roi, max_depth_m) gives the same labels as on a full
  /// id image, except that instance_ids holds only what that pass drew.
  struct IdRegion {
    cv::Rect roi;
    double max_depth_m = 0;
  };
  IdRegion RegionForIds(const mjData* d, const Frame& frame) const;

  const LabelIndex& index() const { return index_; }
  const LabelOptions& options() const { return options_; }

 private:
  const mjModel* model_;
  LabelOptions options_;
  LabelIndex index_;
  std::vector<char> item_wanted_;  // per instance, then per part: options_.wanted
};

}  // namespace mjr
