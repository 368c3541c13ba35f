#include "apps/eval_command.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/detect_options.h"
#include "common/progress_bar.h"
#include "sensor/corruption.h"
#include "training/eval/evaluate.h"
#include "training/eval/report.h"

namespace mjr::app {
namespace {

struct EvalArgs {
  std::vector<std::string> cascades;
  std::string data, cls, out;
  DetectFlags flags;
  bool no_roc = false;
  int sheet = 24;
  double skin_gate = 0;
  std::string corruptions;        // "" = none, "all", or names separated by commas
  std::string severities = "1-5";  // "A-B" or values separated by commas
  uint64_t corruption_seed = 1;
  int images = 0;  // 0: every image of the class
};

// "all" (every corruption a dataset can take: those without depth), "benchmark" (ImageNet-C's
// benchmark ten, training::BenchmarkCorruptions()) or "a,b,c".
std::vector<std::string> CorruptionList(const std::string& text) {
  std::vector<std::string> out;
  if (text == "benchmark") return training::BenchmarkCorruptions();
  if (text == "all") {
    for (const std::string& n : sensor::CorruptionNames()) {
      if (!sensor::FindCorruption(n).needs_depth) out.push_back(n);
    }
    return out;
  }
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string name = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (name.empty()) throw std::invalid_argument("--corruptions '" + text + "': an empty name");
    sensor::FindCorruption(name);  // names the unknown value and the known ones
    out.push_back(name);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// "1-5", "2" or "1,3,5": severities in 1..5.
std::vector<int> SeverityList(const std::string& text) {
  auto number = [&](const std::string& s) {
    if (s.size() != 1 || s[0] < '1' || s[0] > '5') {
      throw std::invalid_argument("--severities '" + text + "': '" + s + "' is not a severity 1..5");
    }
    return s[0] - '0';
  };
  std::vector<int> out;
  const size_t dash = text.find('-');
  if (dash != std::string::npos) {
    const int lo = number(text.substr(0, dash)), hi = number(text.substr(dash + 1));
    if (lo > hi) throw std::invalid_argument("--severities '" + text + "': an empty range");
    for (int s = lo; s <= hi; ++s) out.push_back(s);
    return out;
  }
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    out.push_back(number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int RunEval(const EvalArgs& a) {
  training::EvalRequest rq;
  rq.data = a.data;
  rq.cls = a.cls;
  rq.detect = a.flags.Options();
  rq.roc = !a.no_roc;
  rq.skin.min_share = a.skin_gate;
  rq.skin.Validate();
  if (a.sheet < 0) throw std::invalid_argument("--sheet " + std::to_string(a.sheet) + " must be >= 0");
  rq.sheet_tiles = a.sheet;
  rq.max_images = a.images;
  for (const std::string& c : a.cascades) rq.cascades.push_back(training::EvalCascade::Parse(c));
  training::RobustnessRequest robust;
  if (!a.corruptions.empty()) {
    robust.corruptions = CorruptionList(a.corruptions);
    robust.severities = SeverityList(a.severities);
    robust.seed = a.corruption_seed;
    training::CheckRobustnessRequest(robust);  // before the clean scoring, not after it
  }
  std::vector<std::string> files;
  training::LoadTruth(rq.data, rq.cls, &files, rq.max_images);  // fail fast on a bad dataset or class

  ProgressStyle style;
  style.unit = "images";
  ProgressBar bar(static_cast<double>(files.size() * rq.cascades.size()), 0, stderr, style);
  const std::vector<training::EvalResult> results =
      training::Evaluate(rq, [&](int c, int done, int all) {
        bar.Update(static_cast<long>(c) * all + done);
      });
  bar.Finish();
  std::vector<training::RobustnessReport> robustness;
  if (!robust.corruptions.empty()) {
    robust.eval = rq;
    const long jobs = static_cast<long>(1 + robust.corruptions.size() * robust.severities.size());
    ProgressBar rbar(static_cast<double>(files.size() * rq.cascades.size() * jobs), 0, stderr, style);
    robustness = training::EvaluateRobustness(robust, [&](long done, long) { rbar.Update(done); });
    rbar.Finish();
  }
  std::vector<training::CascadeReport> reports;
  std::vector<cv::Mat> sheets;
  for (const auto& r : results) {
    reports.push_back(r.report);
    sheets.push_back(r.contact_sheet);
  }
  training::WriteReport(a.out, reports, sheets, robustness);
  std::printf("%s on %s (%zu images):\n%s", a.cls.c_str(), a.data.c_str(), files.size(),
              training::SummaryTable(results).c_str());
  for (const training::RobustnessReport& r : robustness) {
    std::printf("%s under %zu corruptions x %zu severities: clean AP50 %.3f, mPC %.3f, rPC %.1f %%\n",
                r.cascade.c_str(), robust.corruptions.size(), robust.severities.size(),
                r.clean.ap50, r.mpc, 100 * r.rpc);
  }
  if (!robustness.empty()) std::printf("robustness: %s/robustness.{md,csv,json,png}\n", a.out.c_str());
  std::printf("report: %s/%s\n", a.out.c_str(),
              results.size() == 1 ? "metrics.{json,md,csv}, roc.png, recall_by_distance.png"
                                  : "comparison.{md,csv}, roc.png, <cascade>/metrics.json");
  return 0;
}

}  // namespace

std::function<int()> AddEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Score cascades on a generated dataset: recall, false share, FPPI, AP50, ROC");
  cmd->add_option("--cascade", args->cascades,
                  "Cascade XML (repeat to compare; FILE:mirror runs it on mirrored images)")
      ->required();
  cmd->add_option("--data", args->data, "Dataset folder made by mjrescue generate")->required();
  cmd->add_option("--class", args->cls, "Class to score (face_frontal, chair, ...)")->required();
  cmd->add_option("--out", args->out, "Report folder")->required();
  AddDetectFlags(cmd, &args->flags);
  cmd->add_option("--skin-gate", args->skin_gate,
                  "After the cascade, keep a face or hand detection only when at least this "
                  "share of its box centre is skin-coloured (0 = off)")
      ->capture_default_str();
  cmd->add_flag("--no-roc", args->no_roc, "Skip the curve of the first k stages (faster)");
  cmd->add_option("--sheet", args->sheet, "Examples on the contact sheet (misses and false ones)")
      ->capture_default_str();
  cmd->add_option("--corruptions", args->corruptions,
                  "Also score every image corrupted by these (NAME,NAME,..., benchmark or all; "
                  "docs/corruptions.md): mPC and rPC in robustness.{md,csv,json,png}");
  cmd->add_option("--severities", args->severities, "Severities of --corruptions: A-B or A,B,...")
      ->capture_default_str();
  cmd->add_option("--corruption-seed", args->corruption_seed, "Seed of the corruptions' draws")
      ->capture_default_str();
  cmd->add_option("--images", args->images,
                  "Score only N of the class's images, evenly spaced in record order (0: all)")
      ->capture_default_str();
  return [cmd, args]() -> int { return cmd->parsed() ? RunEval(*args) : -1; };
}

}  // namespace mjr::app
