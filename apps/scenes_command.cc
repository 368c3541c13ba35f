#include "apps/scenes_command.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "common/file_io.h"
#include "common/png.h"
#include "common/random.h"
#include "scenes/mjcf.h"
#include "scenes/placement.h"
#include "scenes/scenario.h"
#include "scenes/world.h"
#include "sensor/exposure.h"
#include "sim/egl_context.h"
#include "sim/frame_io.h"
#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "sim/renderer.h"

namespace mjr::app {
namespace {

struct ScenesArgs {
  std::string source;  // world name or scenario file
  std::optional<uint64_t> seed;
  std::string out;
  int tile_width = 320, tile_height = 240;
  int views = 5;
  bool shadows = true;
  bool no_exposure = false;
};

double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool IsScenarioFile(const std::string& s) {
  return s.size() > 5 && (s.ends_with(".yaml") || s.ends_with(".yml"));
}

// Builds a world by name or a scenario file; --seed overrides the scenario's seed.
scenes::BuiltScene BuildSource(const ScenesArgs& a) {
  if (IsScenarioFile(a.source)) {
    scenes::Scenario s = scenes::LoadScenario(a.source);
    if (a.seed) s.seed = *a.seed;
    return scenes::BuildScenario(s);
  }
  return scenes::BuildWorld(a.source, a.seed.value_or(1));
}

int RunList() {
  for (const auto& w : scenes::ListWorlds()) {
    std::printf("%-14s %-6s %s\n", w.name.c_str(), w.split.c_str(), w.description.c_str());
  }
  return 0;
}

int RunExport(const ScenesArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const scenes::BuiltScene scene = BuildSource(a);
  const double build_ms = Ms(t0);
  scene.doc.Write(a.out);
  std::printf(
      "wrote %s/scene.xml (+%zu asset files): world %s (%s), seed %llu, layout %s, lighting %s, "
      "%zu labelled bodies, built in %.0f ms\n",
      a.out.c_str(), scene.doc.files().size(), scene.world.c_str(), scene.split.c_str(),
      static_cast<unsigned long long>(scene.seed), scene.layout.c_str(), scene.lighting.c_str(),
      scene.labelled_bodies.size(), build_ms);
  return 0;
}

// True if the straight line from p to the target box crosses no occupied floor cell
// before reaching the box (grown by 0.3 m).
bool LineOfSight(const scenes::FloorPlan& f, const Eigen::Vector2d& p, const scenes::Aabb& target) {
  const scenes::Aabb near = scenes::GrownXY(target, 0.3);
  const Eigen::Vector2d t = target.centre().head<2>();
  const double len = (t - p).norm();
  for (double s = 0.3; s < len; s += 0.5 * f.cell_m) {
    const Eigen::Vector2d q = p + (t - p) * (s / len);
    if (q.x() >= near.lo.x() && q.x() <= near.hi.x() && q.y() >= near.lo.y() &&
        q.y() <= near.hi.y())
      return true;
    if (!f.IsFree(q.x(), q.y(), 0.0)) return false;
  }
  return true;
}

// A free pose at robot height looking at `target` from 2.5-6 m with a clear line of
// sight on the floor plan, or nullopt.
std::optional<CameraSpec> ViewOf(const scenes::BuiltScene& s, const scenes::Aabb& target,
                                 Rng& rng) {
  const Eigen::Vector3d c = target.centre();
  for (int k = 0; k < 120; ++k) {
    const double ang = rng.Uniform(0, 2 * M_PI), dist = rng.Uniform(2.5, 6.0);
    const Eigen::Vector2d p(c.x() + dist * std::cos(ang), c.y() + dist * std::sin(ang));
    if (!s.floor.IsFree(p.x(), p.y(), 0.35) || !LineOfSight(s.floor, p, target)) continue;
    CameraSpec cam;
    cam.p_WC = Eigen::Vector3d(p.x(), p.y(), 0.5);
    cam.yaw_deg = std::atan2(c.y() - p.y(), c.x() - p.x()) * 180 / M_PI;
    cam.pitch_deg = std::clamp(std::atan2(c.z() - 0.5, dist) * 180 / M_PI, -25.0, 20.0);
    return cam;
  }
  return std::nullopt;
}

void Caption(cv::Mat& tile, const std::string& text) {
  cv::rectangle(tile, cv::Rect(0, 0, tile.cols, 18), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(tile, text, cv::Point(4, 13), cv::FONT_HERSHEY_SIMPLEX, tile.cols < 300 ? 0.33 : 0.4,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

int RunPreview(const ScenesArgs& a) {
  if (a.tile_width < 64 || a.tile_height < 48)
    throw std::invalid_argument("--tile must be at least 64x48");
  if (a.views < 1 || a.views > 11)
    throw std::invalid_argument("--views " + std::to_string(a.views) + " must be in [1, 11]");
  auto t0 = std::chrono::steady_clock::now();
  const scenes::BuiltScene scene = BuildSource(a);
  const double build_ms = Ms(t0);
  t0 = std::chrono::steady_clock::now();
  Simulation sim;
  sim.source = scene.world;
  sim.model = scenes::LoadDocument(scene.doc, scene.world);
  {
    ScopedMujocoModelFile scope(sim.source);
    sim.data = MakeData(sim.model.get());
  }
  const double load_ms = Ms(t0);
  auto egl = EglContext::Create();
  RendererOptions ro;
  ro.width = a.tile_width;
  ro.height = a.tile_height;
  ro.shadows = a.shadows;
  Renderer renderer(sim.model.get(), ro);

  // Viewpoints: victims first, then chairs and plants, then anything else.
  // Victims, chairs and plants take turns, then everything else.
  std::vector<scenes::Aabb> targets;
  std::vector<std::vector<scenes::Aabb>> by_kind(3);
  const char* kinds[3] = {"victim", "chair", "plant"};
  for (const auto& o : scene.objects) {
    for (int k = 0; k < 3; ++k) {
      if (o.kind == kinds[k]) by_kind[k].push_back(o.bounds_W);
    }
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (i < by_kind[k].size()) targets.push_back(by_kind[k][i]);
    }
  }
  for (const auto& o : scene.objects) targets.push_back(o.bounds_W);
  std::vector<cv::Mat> tiles;
  double render_ms = 0;
  sensor::ExposureOptions exposure;
  exposure.enabled = !a.no_exposure;
  Rng rng = Rng::Derive(scene.seed, "preview");
  for (size_t t = 0; t < targets.size() && static_cast<int>(tiles.size()) < a.views; ++t) {
    const auto cam = ViewOf(scene, targets[t], rng);
    if (!cam) continue;
    t0 = std::chrono::steady_clock::now();
    const Frame f = renderer.Render(sim.data.get(), *cam, kRenderRgb);
    render_ms += Ms(t0);
    // The robot camera's auto-exposure, as in generate and the run loop.
    cv::Mat rgb = f.rgb.clone();
    Rng noise = Rng::Derive(scene.seed, "preview_exposure", tiles.size());
    sensor::ApplyExposure(rgb, exposure, noise);
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    char text[128];
    std::snprintf(text, sizeof text, "(%.1f, %.1f, 0.5) yaw %.0f", cam->p_WC.x(), cam->p_WC.y(),
                  cam->yaw_deg);
    Caption(bgr, text);
    tiles.push_back(bgr);
  }
  // Top view: ceilings moved out of the way, camera high above the site centre.
  mjModel* m = sim.model.get();
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name && std::string(name) == "ceiling") m->geom_pos[3 * g + 2] = -1000;
  }
  mj_forward(m, sim.data.get());
  {
    const Eigen::Vector3d c = scene.site_W.centre();
    const double half_fovy = 0.5 * m->vis.global.fovy * M_PI / 180;
    const double aspect = static_cast<double>(a.tile_width) / a.tile_height;
    const double half_x = scene.site_W.size().x() / 2, half_y = scene.site_W.size().y() / 2;
    // Heading +y puts world x across the image (the long side for wide sites).
    const bool wide = half_x >= half_y;
    const double across = wide ? half_x : half_y, along = wide ? half_y : half_x;
    const double h =
        1.05 * std::max(along / std::tan(half_fovy), across / (std::tan(half_fovy) * aspect));
    CameraSpec top;
    top.p_WC = Eigen::Vector3d(c.x(), c.y(), h);
    top.yaw_deg = wide ? 90 : 0;
    top.pitch_deg = -89.9;
    const Frame f = renderer.Render(sim.data.get(), top, kRenderRgb);
    cv::Mat bgr;
    cv::cvtColor(f.rgb, bgr, cv::COLOR_RGB2BGR);
    char text[128];
    std::snprintf(text, sizeof text, "%s %llu (%s) %s, %s", scene.world.c_str(),
                  static_cast<unsigned long long>(scene.seed), scene.split.c_str(),
                  scene.layout.c_str(), scene.lighting.c_str());
    Caption(bgr, text);
    tiles.push_back(bgr);
  }
  // Compose the sheet: three columns.
  const int cols = std::min<int>(3, static_cast<int>(tiles.size()));
  const int rows = (static_cast<int>(tiles.size()) + cols - 1) / cols;
  cv::Mat sheet(rows * a.tile_height, cols * a.tile_width, CV_8UC3, cv::Scalar(40, 40, 40));
  for (size_t i = 0; i < tiles.size(); ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    tiles[i].copyTo(
        sheet(cv::Rect(c * a.tile_width, r * a.tile_height, a.tile_width, a.tile_height)));
  }
  const std::string png = EncodePng(sheet, 9);
  WriteFileAtomic(a.out, png);
  std::printf(
      "wrote %s (%dx%d, %zu views, %zu bytes): world %s, seed %llu; build %.0f ms, load %.0f ms, "
      "render %.1f ms per view (%s)\n",
      a.out.c_str(), sheet.cols, sheet.rows, tiles.size(), png.size(), scene.world.c_str(),
      static_cast<unsigned long long>(scene.seed), build_ms, load_ms,
      tiles.size() > 1 ? render_ms / (tiles.size() - 1) : 0.0, egl->description().c_str());
  return 0;
}

}  // namespace

std::function<int()> AddScenesCommand(CLI::App& app) {
  auto args = std::make_shared<ScenesArgs>();
  CLI::App* cmd =
      app.add_subcommand("scenes", "World templates: list, export as MJCF, preview contact sheets");
  cmd->require_subcommand(1);
  CLI::App* list = cmd->add_subcommand("list", "List the shipped worlds with their train/test tag");
  CLI::App* exp =
      cmd->add_subcommand("export", "Write a world or scenario as DIR/scene.xml plus assets");
  CLI::App* prev = cmd->add_subcommand("preview", "Render a contact sheet of a world or scenario");
  for (CLI::App* c : {exp, prev}) {
    c->add_option("source", args->source, "World name (see `scenes list`) or scenario .yaml file")
        ->required();
    c->add_option("--seed", args->seed, "World seed (default 1; overrides a scenario's seed)");
  }
  exp->add_option("--out", args->out, "Output folder")->required();
  prev->add_option("--out", args->out, "Output PNG file")->required();
  prev->add_option("--tile-width", args->tile_width, "Width of each view, pixels")
      ->capture_default_str();
  prev->add_option("--tile-height", args->tile_height, "Height of each view, pixels")
      ->capture_default_str();
  prev->add_option("--views", args->views, "Views from robot height (0.5 m), plus one from above")
      ->capture_default_str();
  prev->add_flag(
      "--no-shadows", [args](int64_t) { args->shadows = false; }, "Render without shadows");
  prev->add_flag("--no-exposure", args->no_exposure,
                 "Show the views as rendered, without the robot camera's auto-exposure");
  return [list, exp, prev, args]() -> int {
    if (list->parsed()) return RunList();
    if (exp->parsed()) return RunExport(*args);
    if (prev->parsed()) return RunPreview(*args);
    return -1;
  };
}

}  // namespace mjr::app
