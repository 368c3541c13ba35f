// How often OpenCV's stock frontal face cascade (haarcascade_frontalface_alt2.xml, trained
// on photographs) fires on our painted victim faces, by distance, and on confusers.
// Prints figures; asserts nothing. Usage: face_cascade_bench [victims=40] [cascade.xml]

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "scenes/asset_factory.h"
#include "sim/egl_context.h"
#include "sim/labels.h"
#include "sim/model.h"
#include "sim/renderer.h"

namespace {

using namespace mjr;
using namespace mjr::scenes;

MjcfDocument Stage() {
  MjcfDocument doc;
  doc.extent = 10;
  Geom floor;
  floor.type = "plane";
  floor.size = {30, 30, 0.1};
  floor.rgba = Eigen::Vector4d(0.45, 0.45, 0.45, 1);
  doc.worldbody.geoms.push_back(floor);
  Light key;
  key.pos = {-2, 1, 4};
  key.dir = Eigen::Vector3d(0.6, -0.2, -1).normalized();
  key.diffuse = {0.75, 0.75, 0.75};
  key.directional = true;
  doc.worldbody.lights.push_back(key);
  return doc;
}

bool Inside(const cv::Rect& r, const PixelBox& b) {
  const double cx = r.x + r.width / 2.0, cy = r.y + r.height / 2.0;
  return cx >= b.x && cx < b.x + b.w && cy >= b.y && cy < b.y + b.h;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 40;
  const std::string xml =
      argc > 2 ? argv[2] : "/usr/share/opencv4/haarcascades/haarcascade_frontalface_alt2.xml";
  cv::CascadeClassifier cascade;
  if (!cascade.load(xml)) {
    std::fprintf(stderr, "face_cascade_bench: cannot load %s (install opencv-data)\n", xml.c_str());
    return 1;
  }
  const auto gl = EglContext::Create();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "mjrescue_face_cascade_bench";
  const std::vector<double> distances = {1.0, 1.5, 2.0, 3.0};
  std::vector<int> hits(distances.size(), 0);
  int false_alarms = 0, frames = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    MjcfDocument doc = Stage();
    Rng rng = Rng::Derive(2024, "bench_victim", i);
    AssetOptions o;
    o.variant = "standing";
    Body v = MakeAsset(doc, "victim", "1", rng, o);
    v.Place({0, 0, 0}, M_PI);
    doc.worldbody.children.push_back(v);
    std::filesystem::remove_all(dir);
    doc.Write(dir);
    auto m = LoadModelFromFile(dir / "scene.xml");
    auto d = MakeData(m.get());
    RendererOptions ro;
    ro.shadows = false;
    Renderer r(m.get(), ro);
    Labeller lab(m.get(), {});
    // Face height: the head part's centre.
    double face_z = 1.6;
    for (size_t k = 0; k < distances.size(); ++k) {
      CameraSpec cam;
      cam.p_WC = {-distances[k], 0, face_z};
      cam.fovy_deg = 45;
      const Frame f = r.Render(d.get(), cam, kRenderAll);
      const FrameLabels L = lab.Label(d.get(), f, r);
      PixelBox head;
      for (const auto& obj : L.objects) {
        if (obj.part && *obj.part == "head") {
          head = obj.bbox_visible;
          face_z = obj.pose_world.position.z();
        }
      }
      cv::Mat grey;
      cv::cvtColor(f.rgb, grey, cv::COLOR_RGB2GRAY);
      std::vector<cv::Rect> faces;
      cascade.detectMultiScale(grey, faces, 1.1, 3, 0, cv::Size(20, 20));
      bool hit = false;
      for (const auto& fr : faces) {
        if (Inside(fr, head))
          hit = true;
        else
          ++false_alarms;
      }
      hits[k] += hit;
      ++frames;
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "haarcascade_frontalface_alt2 on %d random standing victims, frontal, camera at face height, "
      "400x300, fovy 45:\n",
      n);
  for (size_t k = 0; k < distances.size(); ++k) {
    std::printf("  %.1f m: fired on the face in %d / %d (%.0f%%)\n", distances[k], hits[k], n,
                100.0 * hits[k] / n);
  }
  std::printf("  detections elsewhere: %d in %d frames\n", false_alarms, frames);
  std::printf(
      "  %.1f s total (%.0f ms per victim: build, write, load, 4 renders + labels + detection)\n",
      secs, 1000 * secs / n);
  std::filesystem::remove_all(dir);
  return 0;
}
