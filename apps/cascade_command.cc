#include "apps/cascade_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "sensor/cascade.h"

namespace mjr::app {

std::function<int()> AddCascadeCommand(CLI::App& app) {
  struct Args {
    std::string in, out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("cascade", "Transform cascade files");
  cmd->require_subcommand(1);
  CLI::App* mirror = cmd->add_subcommand(
      "mirror", "Write the cascade of the mirror image (left profiles become right ones)");
  mirror->add_option("in", args->in, "Cascade XML")->required();
  mirror->add_option("out", args->out, "Mirrored cascade XML to write")->required();
  return [mirror, args]() -> int {
    if (!mirror->parsed()) return -1;
    const sensor::CascadeModel model = sensor::LoadCascade(args->in);
    sensor::SaveCascade(sensor::MirrorCascade(model), args->out);
    std::printf("wrote %s: %s mirrored (%zu stages)\n", args->out.c_str(), args->in.c_str(),
                model.stages.size());
    return 0;
  };
}

}  // namespace mjr::app
