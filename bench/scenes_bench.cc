// Time to build each shipped world and to render a 400x300 frame of it at robot height,
// with and without shadows, on this machine. Prints one line per world and seed.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "scenes/world.h"
#include "sim/egl_context.h"
#include "sim/model.h"
#include "sim/renderer.h"

namespace {

double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Mean milliseconds per frame over `n` frames from the free cells of the floor plan.
double RenderMs(const mjr::scenes::BuiltScene& s, const mjModel* m, mjData* d, bool shadows,
                int n) {
  mjr::RendererOptions ro;
  ro.shadows = shadows;
  mjr::Renderer r(m, ro);
  int done = 0;
  double total = 0;
  for (int k = 0; done < n && k < 10000; ++k) {
    const double x = s.site_W.lo.x() + std::fmod(k * 0.6180339887, 1.0) * s.site_W.size().x();
    const double y = s.site_W.lo.y() + std::fmod(k * 0.7548776662, 1.0) * s.site_W.size().y();
    if (!s.floor.IsFree(x, y, 0.3)) continue;
    mjr::CameraSpec cam;
    cam.p_WC = Eigen::Vector3d(x, y, 0.5);
    cam.yaw_deg = 137.5 * k;
    const auto t0 = std::chrono::steady_clock::now();
    r.Render(d, cam, mjr::kRenderAll);
    if (done > 0) total += Ms(t0);  // the first frame uploads textures
    ++done;
  }
  return done > 1 ? total / (done - 1) : 0;
}

}  // namespace

// Reference: the built-in default scene (a small room), so that figures taken on a loaded
// machine can be compared as ratios.
double ReferenceMs() {
  auto m = mjr::LoadModelFromFile(std::filesystem::path(MJRESCUE_SOURCE_DIR) / "scenes" /
                                  "builtin" / "default.xml");
  auto d = mjr::MakeData(m.get());
  mjr::RendererOptions ro;
  ro.shadows = false;
  mjr::Renderer r(m.get(), ro);
  mjr::CameraSpec cam;
  cam.name = "robot";
  r.Render(d.get(), cam, mjr::kRenderAll);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 10; ++i) r.Render(d.get(), cam, mjr::kRenderAll);
  return Ms(t0) / 10;
}

int main() {
  auto egl = mjr::EglContext::Create();
  const double ref = ReferenceMs();
  std::printf("reference: builtin default.xml, no shadows: %.1f ms per frame\n", ref);
  std::printf("%-14s %4s %7s %6s %8s %8s %12s %10s %10s\n", "world", "seed", "geoms", "lights",
              "build_ms", "load_ms", "noshadow_ms", "shadow_ms", "x_ref");
  for (const auto& w : mjr::scenes::ListWorlds()) {
    for (uint64_t seed : {1u, 2u}) {
      auto t0 = std::chrono::steady_clock::now();
      const auto s = mjr::scenes::BuildWorld(w.name, seed);
      const double build_ms = Ms(t0);
      const auto dir = std::filesystem::temp_directory_path() / ("mjrescue_bench_" + w.name);
      s.doc.Write(dir);
      t0 = std::chrono::steady_clock::now();
      auto m = mjr::LoadModelFromFile(dir / "scene.xml");
      auto d = mjr::MakeData(m.get());
      const double load_ms = Ms(t0);
      const double plain = RenderMs(s, m.get(), d.get(), false, 11);
      const double shadow = RenderMs(s, m.get(), d.get(), true, 6);
      std::printf("%-14s %4llu %7d %6d %8.0f %8.0f %12.1f %10.1f %10.1f\n", w.name.c_str(),
                  static_cast<unsigned long long>(seed), m->ngeom, m->nlight, build_ms, load_ms,
                  plain, shadow, plain / ref);
      std::fflush(stdout);
      std::filesystem::remove_all(dir);
    }
  }
  std::printf("renderer: %s, 400x300 RGB + depth + ids\n", egl->description().c_str());
  return 0;
}
