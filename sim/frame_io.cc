#include "sim/frame_io.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace mjr {
namespace {

nlohmann::ordered_json BoxJson(const PixelBox& b) { return {b.x, b.y, b.w, b.h}; }

nlohmann::ordered_json PoseJson(const PoseRecord& p) {
  nlohmann::ordered_json j;
  j["position"] = {p.position.x(), p.position.y(), p.position.z()};
  j["quaternion_wxyz"] = {p.orientation.w(), p.orientation.x(), p.orientation.y(),
                          p.orientation.z()};
  return j;
}

// Rounds to 1e-6 so that labels.json does not carry float noise into diffs.
double R6(double v) { return std::round(v * 1e6) / 1e6; }

PoseRecord Rounded(PoseRecord p) {
  for (int i = 0; i < 3; ++i) p.position[i] = R6(p.position[i]);
  p.orientation.coeffs() = p.orientation.coeffs().unaryExpr([](double v) { return R6(v); });
  return p;
}

}  // namespace

nlohmann::ordered_json LabelsToJson(const FrameLabels& labels) {
  const CameraIntrinsics& k = labels.intrinsics;
  nlohmann::ordered_json j;
  j["width"] = k.width;
  j["height"] = k.height;
  PoseRecord cam;
  cam.position = labels.X_WC.translation();
  cam.orientation = Eigen::Quaterniond(labels.X_WC.linear()).normalized();
  if (cam.orientation.w() < 0) cam.orientation.coeffs() *= -1;
  j["camera"] = {{"fx", R6(k.fx)},
                 {"fy", R6(k.fy)},
                 {"cx", R6(k.cx)},
                 {"cy", R6(k.cy)},
                 {"fovy_deg", R6(k.fovy_deg)},
                 {"fovx_deg", R6(k.fovx_deg())},
                 {"near_m", R6(k.near_m)},
                 {"far_m", R6(k.far_m)},
                 {"frame", "x right, y down, z forward (OpenCV)"},
                 {"pose_world", PoseJson(Rounded(cam))}};
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const ObjectLabel& o : labels.objects) {
    nlohmann::ordered_json e;
    e["class"] = o.cls;
    e["instance_id"] = o.instance_id;
    e["name"] = o.name;
    e["part"] = o.part ? nlohmann::ordered_json(*o.part) : nlohmann::ordered_json(nullptr);
    e["bbox_visible"] = BoxJson(o.bbox_visible);
    e["bbox_full"] = BoxJson(o.bbox_full);
    e["visible_fraction"] = R6(o.visible_fraction);
    e["truncation"] = R6(o.truncation);
    e["distance_m"] = R6(o.distance_m);
    e["visible_pixels"] = o.visible_pixels;
    e["unoccluded_pixels"] = o.unoccluded_pixels;
    e["pose_camera"] = PoseJson(Rounded(o.pose_camera));
    e["pose_world"] = PoseJson(Rounded(o.pose_world));
    e["face_yaw_deg"] = o.face_yaw_deg ? nlohmann::ordered_json(R6(*o.face_yaw_deg))
                                       : nlohmann::ordered_json(nullptr);
    objects.push_back(std::move(e));
  }
  j["objects"] = std::move(objects);
  return j;
}

cv::Mat DepthToMillimetres(const cv::Mat& depth_m) {
  cv::Mat out(depth_m.size(), CV_16UC1);
  for (int y = 0; y < depth_m.rows; ++y) {
    const float* src = depth_m.ptr<float>(y);
    uint16_t* dst = out.ptr<uint16_t>(y);
    for (int x = 0; x < depth_m.cols; ++x) {
      const double mm = std::round(double(src[x]) * 1000.0);
      dst[x] = (mm <= 0 || mm > 65535) ? 0 : static_cast<uint16_t>(mm);
    }
  }
  return out;
}

void WriteFrame(const std::filesystem::path& dir, const Frame& frame, const FrameLabels& labels) {
  AtomicFileSet files(dir);
  cv::Mat bgr;
  cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
  files.AddImage("rgb.png", bgr);
  files.AddImage("depth.png", DepthToMillimetres(frame.depth_m));
  files.AddImage("instances.png", labels.instance_ids);
  files.AddText("labels.json", LabelsToJson(labels).dump(1) + "\n");
  files.Commit();
}

}  // namespace mjr
