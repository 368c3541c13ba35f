// generate_bench: labelled images per second of `mjrescue generate`'s image pipeline at
// 400x300 (viewpoint sampling with retries, RGB + depth + geom ids, labels, filters, masks
// and RLE, PNG encoding) and its ratio to bare RGB + depth rendering of the same accepted
// viewpoints, measured in one run on the same scenes.
//
//   generate_bench [--count N] [--world NAME | --mjcf FILE] [--seed S]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "common/png.h"
#include "sim/egl_context.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/image_maker.h"
#include "training/dataset/job_plan.h"
#include "training/dataset/scene_source.h"

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  int count = 1000;
  std::string world = "office", mjcf;
  uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--count"))
      count = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--world"))
      world = argv[i + 1];
    else if (!std::strcmp(argv[i], "--mjcf"))
      mjcf = argv[i + 1];
    else if (!std::strcmp(argv[i], "--seed"))
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else {
      std::fprintf(stderr,
                   "usage: generate_bench [--count N] [--world NAME | --mjcf FILE] [--seed S]\n");
      return 2;
    }
  }
  using namespace mjr::training;
  try {
    auto egl = mjr::EglContext::Create();
    // A mixed workload: a quarter each of frontal faces, chairs, whole victims, negatives.
    DatasetConfig cfg;
    cfg.name = "bench";
    const std::string w = mjcf.empty() ? world : mjcf;
    cfg.worlds = {w};
    if (!mjcf.empty()) cfg.world_files[w] = std::filesystem::absolute(mjcf);
    const int q = std::max(1, count / 4);
    cfg.classes = {
        {"face_frontal", q, 0}, {"chair", q, 0}, {"victim", q, 0}, {"plant", 0, count - 3 * q}};
    cfg.viewpoint.images_per_scene = 50;
    cfg.Validate();
    const auto source = MakeSceneSource(cfg.world_files);
    const std::vector<Job> jobs = PlanJobs(cfg);
    std::map<int, std::vector<const Job*>> batches;
    for (const Job& j : jobs) batches[j.batch].push_back(&j);

    double t_build = 0, t_labelled = 0, t_encode = 0, t_bare = 0, t_full = 0, t_label = 0;
    long attempts = 0, renders = 0, iso_passes = 0, iso_pixels = 0;
    int made = 0;
    // Per class: images, time, maker counters, fallback scenes.
    struct PerClass {
      int images = 0, fallbacks = 0;
      double seconds = 0;
      ImageMaker::Counters c;
    };
    std::map<std::string, PerClass> per_class;
    for (const auto& [b, bj] : batches) {
      auto t0 = Clock::now();
      SceneInstance scene = source->Build(w, SceneSeed(seed, b));
      ImageMaker maker(cfg, &scene, seed);
      auto t1 = Clock::now();
      t_build += Seconds(t0, t1);
      for (const Job* j : bj) {
        const ImageMaker::Counters before = maker.counters();
        auto a = Clock::now();
        ImageMaker::Made m = MakeImageWithFallback(cfg, *source, seed, *j, maker);
        auto c = Clock::now();
        PerClass& pc = per_class[std::string(j->positive ? "" : "negative ") + m.record.cls];
        const ImageMaker::Counters& after = maker.counters();
        ++pc.images;
        pc.fallbacks += m.fallback_scenes;
        pc.seconds += Seconds(a, c);
        pc.c.views += after.views - before.views;
        pc.c.views_rejected += after.views_rejected - before.views_rejected;
        pc.c.renders += after.renders - before.renders;
        pc.c.quick_rejected += after.quick_rejected - before.quick_rejected;
        pc.c.label_rejected += after.label_rejected - before.label_rejected;
        pc.c.id_pixels += after.id_pixels - before.id_pixels;
        for (int k = 0; k < ImageMaker::Counters::kPhases; ++k)
          pc.c.seconds[k] += after.seconds[k] - before.seconds[k];
        const std::string png = mjr::EncodePng(m.bgr);
        auto e = Clock::now();
        t_labelled += Seconds(a, c);
        t_encode += Seconds(c, e);
        attempts += m.record.attempts;
        renders += m.renders;
        ++made;
        // Bare rendering of the same viewpoint right after, so both see the same load.
        mjr::CameraSpec cam;
        cam.p_WC = m.record.p_WC;
        cam.yaw_deg = m.record.yaw_deg;
        cam.pitch_deg = m.record.pitch_deg;
        cam.fovy_deg = m.record.fovy_deg;
        auto f = Clock::now();
        maker.renderer().Render(scene.data.get(), cam, mjr::kRenderRgb | mjr::kRenderDepth);
        auto g = Clock::now();
        t_bare += Seconds(f, g);
        // Breakdown for one accepted view: the geom-id pass, then the labels.
        const mjr::Frame full = maker.renderer().Render(scene.data.get(), cam, mjr::kRenderGeomIds);
        auto h = Clock::now();
        const mjr::FrameLabels fl =
            maker.labeller().Label(scene.data.get(), full, maker.renderer());
        iso_passes += fl.isolated_passes;
        iso_pixels += fl.isolated_pixels;
        t_full += Seconds(g, h);
        t_label += Seconds(h, Clock::now());
      }
    }
    const double labelled_rate = made / t_labelled;
    const double written_rate = made / (t_labelled + t_encode);
    const double bare_rate = made / t_bare;
    std::printf("generate_bench: %d images at %dx%d, world %s, %zu scenes (%s)\n", made, cfg.width,
                cfg.height, w.c_str(), batches.size(), egl->description().c_str());
    std::printf("  scene builds:               %.2f s total, %.3f s per scene\n", t_build,
                t_build / batches.size());
    std::printf("  viewpoints tried per image: %.2f, rendered+labelled per image: %.2f\n",
                double(attempts) / made, double(renders) / made);
    std::printf("  bare RGB+depth render:      %.1f images/s (%.1f ms each)\n", bare_rate,
                1000 / bare_rate);
    std::printf("  labelled (in memory):       %.1f images/s (%.1f ms each)\n", labelled_rate,
                1000 / labelled_rate);
    std::printf("  labelled + PNG encode:      %.1f images/s (%.1f ms each)\n", written_rate,
                1000 / written_rate);
    std::printf("  one accepted view: RGB+depth %.1f ms, geom ids %.1f ms, labels %.1f ms\n",
                1000 * t_bare / made, 1000 * t_full / made, 1000 * t_label / made);
    std::printf("  isolated id passes per accepted view: %.2f, covering %.0f pixels\n",
                double(iso_passes) / made, double(iso_pixels) / made);
    std::printf(
        "  per class (first scene's maker; fallback scenes not counted in views/renders):\n");
    for (const auto& [name, pc] : per_class) {
      std::printf(
          "    %-22s %4d images %6.1f ms each; per image: views %.1f, rejected unrendered %.1f, "
          "renders %.2f, id-rejected %.2f, label-rejected %.2f, fallback scenes %.2f\n",
          name.c_str(), pc.images, 1000 * pc.seconds / pc.images, double(pc.c.views) / pc.images,
          double(pc.c.views_rejected) / pc.images, double(pc.c.renders) / pc.images,
          double(pc.c.quick_rejected) / pc.images, double(pc.c.label_rejected) / pc.images,
          double(pc.fallbacks) / pc.images);
      std::printf(
          "    %-22s id pass region: %.0f%% of the image on average\n", "",
          100.0 * pc.c.id_pixels / std::max<long>(1, pc.c.renders) / (cfg.width * cfg.height));
      std::printf(
          "    %-22s ms per image: setup %.2f, sampling %.2f, id passes %.2f, labels %.2f, record "
          "%.2f, "
          "RGB %.2f\n",
          "", 1000 * pc.c.seconds[0] / pc.images, 1000 * pc.c.seconds[1] / pc.images,
          1000 * pc.c.seconds[2] / pc.images, 1000 * pc.c.seconds[3] / pc.images,
          1000 * pc.c.seconds[4] / pc.images, 1000 * pc.c.seconds[5] / pc.images);
    }
    std::printf("  ratio labelled / bare:      %.2f (target >= 0.7)\n", labelled_rate / bare_rate);
    std::printf("  ratio labelled+PNG / bare:  %.2f\n", written_rate / bare_rate);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generate_bench: error: %s\n", e.what());
    return 1;
  }
}
