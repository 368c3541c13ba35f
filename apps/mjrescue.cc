// mjrescue: the command-line tool. Parses arguments, runs one subcommand, prints one line
// per error and exits non-zero on failure. Each subcommand lives in its own
// apps/<name>_command.{h,cc} and registers itself below.

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "apps/cascade_command.h"
#include "apps/corrupt_command.h"
#include "apps/dataset_command.h"
#include "apps/detect_command.h"
#include "apps/eval_command.h"
#include "apps/generate_command.h"
#include "apps/range_sweep_command.h"
#include "apps/render_command.h"
#include "apps/run_command.h"
#include "apps/scenes_command.h"
#include "apps/sweep_command.h"
#include "apps/train_command.h"
#include "apps/visibility_sweep_command.h"

int main(int argc, char** argv) {
  // A file over the size limit (ulimit -f) then fails its write with EFBIG, reported like a
  // full disk, instead of killing the process with a core dump (the default of SIGXFSZ).
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"mjrescue: search-and-rescue robot vision testbed on MuJoCo"};
  app.require_subcommand(1);
  // Each Add*Command registers a subcommand and returns a runner that returns -1 when its
  // subcommand was not the one chosen.
  std::vector<std::function<int()>> commands = {
      mjr::app::AddRenderCommand(app),  mjr::app::AddGenerateCommand(app),
      mjr::app::AddDatasetCommand(app), mjr::app::AddScenesCommand(app),
      mjr::app::AddRunCommand(app),     mjr::app::AddTrainCommand(app),
      mjr::app::AddDetectCommand(app),  mjr::app::AddEvalCommand(app),
      mjr::app::AddCascadeCommand(app), mjr::app::AddRangeSweepCommand(app),
      mjr::app::AddCorruptCommand(app), mjr::app::AddVisibilitySweepCommand(app),
      mjr::app::AddSweepCommand(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "mjrescue: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    for (auto& run : commands) {
      const int rc = run();
      if (rc >= 0) return rc;
    }
  } catch (const std::exception& e) {
    std::string msg = e.what();
    for (char& c : msg) {
      if (c == '\n') c = ' ';
    }
    std::fprintf(stderr, "mjrescue: error: %s\n", msg.c_str());
    return 1;
  }
  return 1;
}
