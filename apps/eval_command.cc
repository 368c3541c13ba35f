#include "apps/eval_command.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/detect_options.h"
#include "common/progress_bar.h"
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
};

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
  for (const std::string& c : a.cascades) rq.cascades.push_back(training::EvalCascade::Parse(c));
  std::vector<std::string> files;
  training::LoadTruth(rq.data, rq.cls, &files);  // fail fast on a bad dataset or class

  ProgressStyle style;
  style.unit = "images";
  ProgressBar bar(static_cast<double>(files.size() * rq.cascades.size()), 0, stderr, style);
  const std::vector<training::EvalResult> results =
      training::Evaluate(rq, [&](int c, int done, int all) {
        bar.Update(static_cast<long>(c) * all + done);
      });
  bar.Finish();
  std::vector<training::CascadeReport> reports;
  std::vector<cv::Mat> sheets;
  for (const auto& r : results) {
    reports.push_back(r.report);
    sheets.push_back(r.contact_sheet);
  }
  training::WriteReport(a.out, reports, sheets);
  std::printf("%s on %s (%zu images):\n%s", a.cls.c_str(), a.data.c_str(), files.size(),
              training::SummaryTable(results).c_str());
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
  return [cmd, args]() -> int { return cmd->parsed() ? RunEval(*args) : -1; };
}

}  // namespace mjr::app
