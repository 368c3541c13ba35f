#include "apps/render_command.h"

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "sim/egl_context.h"
#include "sim/frame_io.h"
#include "sim/labels.h"
#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "sim/renderer.h"

namespace mjr::app {
namespace {

struct RenderArgs {
  std::string model;
  std::string camera;
  std::string pose;
  int width = 400;
  int height = 300;
  double fovy = 0;
  std::string out;
  bool label_bodies = false;
  bool include_hidden = false;
  bool no_shadows = false;
};

CameraSpec ParsePose(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != item.size()) {
      throw std::invalid_argument("--pose '" + text + "': '" + item + "' is not a number");
    }
    v.push_back(x);
  }
  if (v.size() != 5) {
    throw std::invalid_argument("--pose '" + text + "': expected x,y,z,yaw_deg,pitch_deg");
  }
  CameraSpec c;
  c.p_WC = Eigen::Vector3d(v[0], v[1], v[2]);
  c.yaw_deg = v[3];
  c.pitch_deg = v[4];
  return c;
}

int RunRender(const RenderArgs& a) {
  // Validate everything cheap before touching the disk.
  RendererOptions ro;
  ro.width = a.width;
  ro.height = a.height;
  ro.shadows = !a.no_shadows;
  ro.Validate();
  CameraSpec cam;
  if (!a.pose.empty()) cam = ParsePose(a.pose);
  if (!a.camera.empty()) cam.name = a.camera;
  if (a.fovy != 0) cam.fovy_deg = a.fovy;

  Simulation sim = LoadSimulation(a.model);
  ScopedMujocoModelFile scope(a.model);
  auto egl = EglContext::Create();
  Renderer renderer(sim.model.get(), ro);
  LabelOptions lo;
  lo.include_hidden = a.include_hidden;
  lo.label_top_level_bodies = a.label_bodies;
  Labeller labeller(sim.model.get(), lo);
  const Frame frame = renderer.Render(sim.data.get(), cam, kRenderAll);
  const FrameLabels labels = labeller.Label(sim.data.get(), frame, renderer);
  WriteFrame(a.out, frame, labels);
  std::printf("wrote %s/{rgb.png,depth.png,instances.png,labels.json}: %zu labelled objects (%s)\n",
              a.out.c_str(), labels.objects.size(), egl->description().c_str());
  return 0;
}

}  // namespace

std::function<int()> AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render one frame of a MuJoCo model with labels");
  cmd->add_option("model", args->model, "MJCF model file")->required();
  auto* camera = cmd->add_option("--camera", args->camera, "Named camera of the model");
  auto* pose = cmd->add_option("--pose", args->pose, "Free camera: x,y,z,yaw_deg,pitch_deg");
  camera->excludes(pose);
  cmd->add_option("--width", args->width, "Image width in pixels")->capture_default_str();
  cmd->add_option("--height", args->height, "Image height in pixels")->capture_default_str();
  cmd->add_option("--fovy", args->fovy, "Vertical field of view, degrees (default: camera's)");
  cmd->add_option("--out", args->out, "Output folder")->required();
  cmd->add_flag("--label-bodies", args->label_bodies, "Label every top-level body as class 'body'");
  cmd->add_flag("--include-hidden", args->include_hidden,
                "Also list objects behind the camera or fully occluded");
  cmd->add_flag("--no-shadows", args->no_shadows, "Render without shadows (faster)");
  return [cmd, args]() -> int { return cmd->parsed() ? RunRender(*args) : -1; };
}

}  // namespace mjr::app
