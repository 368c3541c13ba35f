#include "apps/dataset_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "training/dataset/dataset_generator.h"
#include "training/dataset/dataset_stats.h"

namespace mjr::app {
namespace {

struct DatasetArgs {
  std::vector<std::string> parts;
  std::string out;
  std::string dir;
  std::string sheet;
  int sheet_count = 16;
};

}  // namespace

std::function<int()> AddDatasetCommand(CLI::App& app) {
  auto args = std::make_shared<DatasetArgs>();
  CLI::App* cmd = app.add_subcommand("dataset", "Work with generated datasets");
  cmd->require_subcommand(1);
  CLI::App* merge = cmd->add_subcommand("merge", "Join shard folders into one dataset");
  merge->add_option("parts", args->parts, "Shard folders (from generate --shard)")->required();
  merge->add_option("--out", args->out, "Output folder (must not exist or be empty)")->required();
  CLI::App* stats = cmd->add_subcommand("stats", "Counts, histograms and a contact sheet");
  stats->add_option("dir", args->dir, "Dataset folder")->required();
  stats->add_option("--sheet", args->sheet, "Contact sheet PNG (default DIR/contact_sheet.png)");
  stats->add_option("--sheet-count", args->sheet_count, "Images on the contact sheet")
      ->capture_default_str();
  return [cmd, merge, stats, args]() -> int {
    if (!cmd->parsed()) return -1;
    if (merge->parsed()) {
      std::vector<std::filesystem::path> parts(args->parts.begin(), args->parts.end());
      training::MergeDatasets(parts, args->out);
      std::printf("merged %zu parts into %s\n", parts.size(), args->out.c_str());
      return 0;
    }
    std::fputs(training::FormatDatasetStats(args->dir).c_str(), stdout);
    const std::filesystem::path sheet = args->sheet.empty()
                                            ? std::filesystem::path(args->dir) / "contact_sheet.png"
                                            : std::filesystem::path(args->sheet);
    const int n = training::WriteContactSheet(args->dir, sheet, args->sheet_count);
    std::printf("contact sheet: %s (%d images)\n", sheet.c_str(), n);
    return 0;
  };
}

}  // namespace mjr::app
