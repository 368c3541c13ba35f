// MuJoCo particle geoms as airborne dust, against depth_haze at the same visibility.
//
// A synthetic view: a camera at the origin looking along +x (400x300, vertical FOV 45 deg)
// at eight fronto-parallel panels at planar depths 1, 2, ..., 8 m, each filling one eighth of
// the image's columns. The dust: N opaque spheres of radius r in the dust colour, placed
// uniformly (seeded) in the camera's view volume (widened by r) between planar depths z0 and
// the farthest panel, at the number density n = 3.912 / (V pi r^2). A ray then meets motes
// at the rate beta = n pi r^2 = 3.912 / V per metre, so the share of a panel still seen is
// exp(-beta L), L the ray's length through the dust (Beer-Lambert; Koschmieder's visibility
// V). Each panel's transmission is measured exactly, from the geom-id pass: the share of its
// pixels in the clean view on which it is still the geom seen. Beside it: that expectation
// (L = (d - z0) sqrt(1 + u^2 + v^2) per pixel, averaged over the panel) and depth_haze's
// exp(-3.912 d / V) over planar depth d. Also the render's cost against N, and how far the
// two images are apart pixel by pixel: a mote pixel is dust or panel, never a blend.
//
//   particle_compare --plot OUT.png [--frames OUT.png] [--radius R] [--seed S] [--draws K] [V ...]
//
// V: visibilities in metres (default 15 and 8). Each visibility is measured on K independent
// placements (default 16): near motes cover much of the image each, so one placement's
// transmission of a near panel is far from its expectation.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "common/file_io.h"
#include "common/png.h"
#include "common/random.h"
#include "sensor/corruption.h"
#include "sim/egl_context.h"
#include "sim/model.h"
#include "sim/renderer.h"
#include "run/plot_panel.h"
#include "training/eval/mem_plot.h"

namespace {

constexpr int kWidth = 400, kHeight = 300, kPanels = 8;
constexpr double kFovyDeg = 45, kCameraZ = 1, kZ0 = 0.1;  // dust from planar depth z0, m
constexpr double kPi = 3.14159265358979323846;

struct Optics {
  double fx, tx, ty;  // focal length (pixels, square), tan of the half FOVs
};

Optics ViewOptics() {
  const double fy = (kHeight / 2.0) / std::tan(kFovyDeg * kPi / 360);
  return {fy, (kWidth / 2.0) / fy, (kHeight / 2.0) / fy};
}

double PanelDepth(int i) { return i + 1.0; }

// Volume of the view frustum widened by r on every side, between planar depths a and b.
double DustVolume(const Optics& o, double r, double a, double b) {
  auto f = [&](double z) {
    return 4 * (o.tx * o.ty * z * z * z / 3 + r * (o.tx + o.ty) * z * z / 2 + r * r * z);
  };
  return f(b) - f(a);
}

struct Mote {
  double x, y, z;  // world, metres
};

// N motes uniform in the widened frustum: rejection from its bounding box.
std::vector<Mote> PlaceMotes(const Optics& o, double r, double z_far, size_t n, uint64_t seed,
                             uint64_t draw) {
  mjr::Rng rng = mjr::Rng::Derive(seed, "particle_compare/motes", draw);
  std::vector<Mote> out;
  out.reserve(n);
  const double ymax = z_far * o.tx + r, hmax = z_far * o.ty + r;
  while (out.size() < n) {
    const double z = rng.Uniform(kZ0, z_far), y = rng.Uniform(-ymax, ymax),
                 h = rng.Uniform(-hmax, hmax);
    if (std::abs(y) <= z * o.tx + r && std::abs(h) <= z * o.ty + r) out.push_back({z, y, kCameraZ + h});
  }
  return out;
}

// The scene: panels first (geom ids 0..7 in every model), then the motes.
std::string SceneXml(const Optics& o, const std::vector<Mote>& motes, double r) {
  std::ostringstream x;
  x.precision(6);
  x << std::fixed;
  x << "<mujoco model=\"particle_compare\">\n"
       "  <statistic extent=\"10\" center=\"4 0 1\"/>\n"
       "  <visual>\n"
       "    <map znear=\"0.001\" zfar=\"20\"/>\n"
       "    <quality numslices=\"24\" numstacks=\"12\"/>\n"
       "    <headlight ambient=\"0.45 0.45 0.45\" diffuse=\"0.5 0.5 0.5\" specular=\"0 0 0\"/>\n"
       "    <global offwidth=\"" << kWidth << "\" offheight=\"" << kHeight << "\"/>\n"
       "  </visual>\n"
       "  <worldbody>\n";
  const double cx = kWidth / 2.0;
  for (int i = 0; i < kPanels; ++i) {
    const double d = PanelDepth(i);
    // Columns [50 i, 50 (i + 1)), less half a pixel each side; image right is world -y.
    const double u0 = i * (kWidth / kPanels) + 0.5, u1 = (i + 1) * (kWidth / kPanels) - 0.5;
    const double y0 = -(u0 - cx) / o.fx * d, y1 = -(u1 - cx) / o.fx * d;
    const double half_h = 1.1 * o.ty * d, thick = 0.005;
    const double grey = i % 2 ? 0.85 : 0.55;
    x << "    <geom name=\"panel" << i << "\" type=\"box\" pos=\"" << d + thick << " "
      << (y0 + y1) / 2 << " " << kCameraZ << "\" size=\"" << thick << " " << std::abs(y0 - y1) / 2
      << " " << half_h << "\" rgba=\"" << grey << " " << grey * 0.9 << " " << grey * 0.8
      << " 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  const cv::Scalar a = mjr::sensor::kDustAirlightBgr;
  for (const Mote& m : motes) {
    x << "    <geom type=\"sphere\" size=\"" << r << "\" pos=\"" << m.x << " " << m.y << " " << m.z
      << "\" rgba=\"" << a[2] / 255 << " " << a[1] / 255 << " " << a[0] / 255
      << " 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

struct PanelResult {
  double depth = 0;
  long pixels = 0;
  double measured = 0;     // share of its clean pixels still showing the panel, mean of draws
  double measured_sd = 0;  // its standard deviation over the draws
  double beer = 0;         // mean of exp(-beta L) over them
  double haze = 0;         // exp(-3.912 d / V)
  double rms_grey = 0;     // RMS grey difference, mote image against depth_haze's
  double mean_motes = 0, mean_haze = 0;  // mean grey over the panel, each image
};

struct Timing {
  double compile_ms = 0, render_ms = 0;
};

double MedianRenderMs(mjr::Renderer& renderer, mjData* d, const mjr::CameraSpec& cam) {
  std::vector<double> ms;
  for (int i = -1; i < 5; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.Render(d, cam, mjr::kRenderAll);
    const double t =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (i >= 0) ms.push_back(t);
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string plot_path, frames_path;
  double radius = 0.05;
  uint64_t seed = 1;
  int draws = 16;
  std::vector<double> visibilities;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plot" && i + 1 < argc)
      plot_path = argv[++i];
    else if (a == "--frames" && i + 1 < argc)
      frames_path = argv[++i];
    else if (a == "--radius" && i + 1 < argc)
      radius = std::stod(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::stoull(argv[++i]);
    else if (a == "--draws" && i + 1 < argc)
      draws = std::stoi(argv[++i]);
    else
      visibilities.push_back(std::stod(a));
  }
  if (visibilities.empty()) visibilities = {15, 8};
  if (plot_path.empty() || !(radius > 0) || draws < 1) {
    std::fprintf(stderr,
                 "usage: particle_compare --plot OUT.png [--frames OUT.png] [--radius R > 0] "
                 "[--seed S] [--draws K >= 1] [V ...]\n");
    return 2;
  }
  try {
    auto egl = mjr::EglContext::Create();
    const Optics o = ViewOptics();
    mjr::CameraSpec cam;
    cam.p_WC = {0, 0, kCameraZ};
    cam.fovy_deg = kFovyDeg;
    mjr::RendererOptions ro;
    ro.width = kWidth;
    ro.height = kHeight;
    ro.shadows = false;
    ro.reflections = false;

    const mjr::MjModelPtr clean_model = mjr::LoadModelFromString(SceneXml(o, {}, radius), "panels");
    const mjr::MjDataPtr clean_data = mjr::MakeData(clean_model.get());
    mjr::Renderer clean_renderer(clean_model.get(), ro);
    const mjr::Frame clean = clean_renderer.Render(clean_data.get(), cam, mjr::kRenderAll);
    const double clean_ms = MedianRenderMs(clean_renderer, clean_data.get(), cam);
    cv::Mat clean_bgr;
    cv::cvtColor(clean.rgb, clean_bgr, cv::COLOR_RGB2BGR);
    const mjr::CameraIntrinsics& k = clean.intrinsics;
    const double z_far = PanelDepth(kPanels - 1) + radius;

    std::printf("particle_compare: %dx%d, vertical FOV %.0f deg, panels at planar depth 1-%d m, "
                "mote radius %.3f m, dust from z0 = %.2f m, seed %llu\n  GL: %s\n",
                kWidth, kHeight, kFovyDeg, kPanels, radius, kZ0,
                static_cast<unsigned long long>(seed), egl->description().c_str());
    std::printf("  render RGB + depth + ids without motes, median of 5: %.1f ms\n", clean_ms);

    std::vector<std::vector<PanelResult>> all;
    std::vector<size_t> counts;
    cv::Mat first_motes, first_haze;
    for (const double v : visibilities) {
      const double beta = mjr::sensor::kKoschmieder / v;
      const double density = beta / (kPi * radius * radius);
      const size_t n =
          static_cast<size_t>(std::llround(density * DustVolume(o, radius, kZ0, z_far)));
      const cv::Mat hazed = mjr::sensor::DepthHaze(clean_bgr, clean.depth_m, v);
      cv::Mat g_haze;
      cv::cvtColor(hazed, g_haze, cv::COLOR_BGR2GRAY);
      std::vector<PanelResult> panels(kPanels);
      std::vector<std::vector<double>> seen(kPanels, std::vector<double>(draws, 0.0));
      Timing tm;
      for (int draw = 0; draw < draws; ++draw) {
        const std::vector<Mote> motes =
            PlaceMotes(o, radius, z_far, n, seed, static_cast<uint64_t>(draw));
        const auto t0 = std::chrono::steady_clock::now();
        const mjr::MjModelPtr model =
            mjr::LoadModelFromString(SceneXml(o, motes, radius), "motes");
        if (draw == 0) {
          tm.compile_ms = std::chrono::duration<double, std::milli>(
                              std::chrono::steady_clock::now() - t0).count();
        }
        const mjr::MjDataPtr data = mjr::MakeData(model.get());
        mjr::RendererOptions mo = ro;
        mo.max_geoms = static_cast<int>(n) + 100;
        mjr::Renderer renderer(model.get(), mo);
        const mjr::Frame dusty = renderer.Render(data.get(), cam, mjr::kRenderAll);
        if (draw == 0) tm.render_ms = MedianRenderMs(renderer, data.get(), cam);
        cv::Mat motes_bgr, g_motes;
        cv::cvtColor(dusty.rgb, motes_bgr, cv::COLOR_RGB2BGR);
        cv::cvtColor(motes_bgr, g_motes, cv::COLOR_BGR2GRAY);
        if (first_motes.empty()) {
          first_motes = motes_bgr;
          first_haze = hazed;
        }
        for (int y = 0; y < k.height; ++y) {
          for (int x = 0; x < k.width; ++x) {
            const int id = clean.geom_ids.at<int>(y, x);
            if (id < 0 || id >= kPanels) continue;
            PanelResult& p = panels[id];
            seen[id][draw] += dusty.geom_ids.at<int>(y, x) == id;
            const double dg = double(g_motes.at<uchar>(y, x)) - g_haze.at<uchar>(y, x);
            p.rms_grey += dg * dg;
            p.mean_motes += g_motes.at<uchar>(y, x);
            if (draw > 0) continue;  // what does not depend on the motes: once
            const double d = clean.id_depth_m.at<float>(y, x);
            const double u = (x + 0.5 - k.cx) / k.fx, w = (y + 0.5 - k.cy) / k.fy;
            ++p.pixels;
            p.depth += d;
            p.beer += std::exp(-beta * (d - kZ0) * std::sqrt(1 + u * u + w * w));
            p.mean_haze += g_haze.at<uchar>(y, x);
          }
        }
      }
      for (int i = 0; i < kPanels; ++i) {
        PanelResult& p = panels[i];
        if (p.pixels == 0) throw std::runtime_error("a panel shows no pixel");
        const double np = static_cast<double>(p.pixels);
        double sum = 0, sq = 0;
        for (double c : seen[i]) {
          sum += c / np;
          sq += (c / np) * (c / np);
        }
        p.measured = sum / draws;
        p.measured_sd =
            draws > 1 ? std::sqrt(std::max(0.0, (sq - draws * p.measured * p.measured) / (draws - 1)))
                      : 0;
        // Sums over the pixels (and, for the mote images, the draws) to means.
        p.depth /= np;
        p.beer /= np;
        p.haze = std::exp(-mjr::sensor::kKoschmieder * p.depth / v);
        p.rms_grey = std::sqrt(p.rms_grey / (np * draws));
        p.mean_motes /= np * draws;
        p.mean_haze /= np;
      }
      all.push_back(panels);
      counts.push_back(n);
      std::printf("\nvisibility %.3g m: beta %.4f /m, n %.2f motes/m^3, N %zu motes; compile %.0f "
                  "ms, render RGB + depth + ids %.1f ms (%.1fx without)\n",
                  v, beta, density, n, tm.compile_ms, tm.render_ms, tm.render_ms / clean_ms);
      std::printf("| planar depth d, m | pixels | motes: t measured (sd of %d draws) | exp(-beta L) | "
                  "depth_haze exp(-3.912 d/V) | mean grey motes / haze | RMS grey difference |\n"
                  "|---|---|---|---|---|---|---|\n", draws);
      for (const PanelResult& p : panels) {
        std::printf("| %.2f | %ld | %.3f (%.3f) | %.3f | %.3f | %.0f / %.0f | %.0f |\n", p.depth,
                    p.pixels, p.measured, p.measured_sd, p.beer, p.haze, p.mean_motes, p.mean_haze, p.rms_grey);
      }
      // Motes to fill a real camera's view to 20 m at this visibility (the sweep's range).
      std::printf("  motes needed to fill this camera's view to 20 m: %.0f\n",
                  density * DustVolume(o, radius, kZ0, 20));
    }

    // The plot: per visibility, depth_haze, Beer-Lambert and the motes at the panels' depths.
    std::vector<mjr::run::Series> series;
    for (size_t s = 0; s < visibilities.size(); ++s) {
      const std::string vs = "V = " + std::to_string(static_cast<int>(std::lround(visibilities[s]))) + " m: ";
      mjr::run::Series haze{vs + "depth_haze exp(-3.912 d/V)", {0}, {1.0}};
      mjr::run::Series beer{vs + "Beer-Lambert along the rays", {0}, {1.0}};
      mjr::run::Series motes{vs + std::to_string(counts[s]) + " motes, measured", {}, {}};
      for (const PanelResult& p : all[s]) {
        haze.x.push_back(p.depth);
        haze.y.push_back(p.haze);
        beer.x.push_back(p.depth);
        beer.y.push_back(p.beer);
        motes.x.push_back(p.depth);
        motes.y.push_back(p.measured);
      }
      series.push_back(haze);
      series.push_back(beer);
      series.push_back(motes);
    }
    cv::Mat plot_bgr;
    {
      mjr::training::MemPlot plot(900, 600);
      pladv(0);
      mjr::run::Panel panel{0.1, 0.95, 0.12, 0.9, "Particle geoms against depth_haze",
                            "planar depth d, m", "transmission t", 0,
                            PanelDepth(kPanels - 1) + 0.5, 0, 1.05};
      mjr::run::DrawPanel(panel, series);
      plot_bgr = plot.Bgr();
    }
    mjr::WriteFileAtomic(plot_path, mjr::EncodePng(plot_bgr));
    std::printf("\nplot: %s\n", plot_path.c_str());
    if (!frames_path.empty()) {
      cv::Mat row;
      cv::hconcat(std::vector<cv::Mat>{clean_bgr, first_motes, first_haze}, row);
      mjr::WriteFileAtomic(frames_path, mjr::EncodePng(row));
      std::printf("frames (clean | motes | depth_haze, V = %.3g m): %s\n", visibilities[0],
                  frames_path.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "particle_compare: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
