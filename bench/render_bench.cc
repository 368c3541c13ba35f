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
    if (a == "--camera" && i + 1 < argc)
      camera = argv[++i];
    else if (a == "--frames" && i + 1 < argc)
      frames = std::stoi(argv[++i]);
    else if (a == "--no-shadows")
      shadows = false;
    else
      model = a;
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
      // The four cases are interleaved frame by frame, so that drifts in machine load
      // affect them alike and the ratios stay meaningful on a shared machine.
      double secs[4] = {0, 0, 0, 0};
      size_t labels = 0;
      const unsigned channels[4] = {mjr::kRenderRgb, mjr::kRenderRgb | mjr::kRenderDepth,
                                    mjr::kRenderAll, mjr::kRenderAll};
      for (int i = -1; i < frames; ++i) {  // i = -1 warms up
        for (int c = 0; c < 4; ++c) {
          const auto t0 = Clock::now();
          const mjr::Frame f = r.Render(sim.data.get(), cam, channels[c]);
          if (c == 3) {
            const size_t n = labeller.Label(sim.data.get(), f, r).objects.size();
            if (i >= 0) labels += n;
          }
          if (i >= 0) secs[c] += std::chrono::duration<double>(Clock::now() - t0).count();
        }
      }
      const double rgb_fps = frames / secs[0], rgbd_fps = frames / secs[1];
      const double ids_fps = frames / secs[2], all_fps = frames / secs[3];
      const size_t n2 = labels;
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
