// Rendering throughput: frames per second at 400x300 and 1024x768 for RGB only, RGB+depth,
// and RGB+depth+instances+labels, on the same scene in one run, with the labelling
// overhead as a ratio. Usage: render_bench [model.xml] [--camera NAME] [--frames N]
//                                          [--no-shadows]

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "sim/egl_context.h"
#include "sim/labels.h"
#include "sim/model.h"
#include "sim/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  std::string model = std::string(MJRESCUE_SOURCE_DIR) + "/scenes/builtin/default.xml";
  std::string camera = "robot";
  int frames = 60;
  bool shadows = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--camera" && i + 1 < argc) camera = argv[++i];
    else if (a == "--frames" && i + 1 < argc) frames = std::stoi(argv[++i]);
    else if (a == "--no-shadows") shadows = false;
    else model = a;
  }
  try {
    auto egl = mjr::EglContext::Create();
    mjr::Simulation sim = mjr::LoadSimulation(model);
    std::printf("render_bench: %s, camera %s, %d frames per case, shadows %s\n  GL: %s\n",
                model.c_str(), camera.c_str(), frames, shadows ? "on" : "off",
                egl->description().c_str());
    std::printf("%-10s %12s %12s %16s %22s %16s\n", "size", "rgb fps", "rgb+depth fps",
                "rgb+depth+ids fps", "rgb+depth+ids+labels fps", "label overhead");
    for (auto [w, h] : {std::pair{400, 300}, std::pair{1024, 768}}) {
      mjr::RendererOptions o;
      o.width = w;
      o.height = h;
      o.shadows = shadows;
      mjr::Renderer r(sim.model.get(), o);
      mjr::Labeller labeller(sim.model.get(), {});
      mjr::CameraSpec cam;
      cam.name = camera;
      auto time_case = [&](unsigned channels, bool label) {
        r.Render(sim.data.get(), cam, channels);  // warm-up
        const auto t0 = Clock::now();
        size_t objects = 0;
        for (int i = 0; i < frames; ++i) {
          const mjr::Frame f = r.Render(sim.data.get(), cam, channels);
          if (label) objects += labeller.Label(sim.data.get(), f, r).objects.size();
        }
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        return std::pair{frames / s, objects};
      };
      const auto [rgb_fps, n0] = time_case(mjr::kRenderRgb, false);
      const auto [rgbd_fps, n1] = time_case(mjr::kRenderRgb | mjr::kRenderDepth, false);
      const auto [ids_fps, n3] = time_case(mjr::kRenderAll, false);
      const auto [all_fps, n2] = time_case(mjr::kRenderAll, true);
      const double overhead = rgbd_fps / all_fps - 1.0;  // extra time per frame, relative
      std::printf("%4dx%-5d %12.1f %12.1f %16.1f %22.1f %15.1f%%   (%zu labels/frame)\n", w, h,
                  rgb_fps, rgbd_fps, ids_fps, all_fps, 100.0 * overhead, n2 / frames);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
