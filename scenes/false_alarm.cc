#include "scenes/false_alarm.h"

#include <stdexcept>

#include "scenes/asset_util.h"

namespace mjr::scenes {

std::vector<std::string> FalseAlarmParts() {
  return {"FalseAlarm", "Head", "Arm", "Hand", "Chest", "Pelvis", "Leg", "Foot"};
}

Body MakeFalseAlarm(const std::string& id, const AssetOptions& options) {
  const std::string part = options.variant.empty() ? "FalseAlarm" : options.variant;
  Eigen::Vector3d size;
  const char* keys[3] = {"size_x_m", "size_y_m", "size_z_m"};
  for (int a = 0; a < 3; ++a) {
    size[a] = internal::Param(options.params, keys[a], 0.3);
    if (!(size[a] > 0 && size[a] <= 10)) {
      throw std::invalid_argument("false_alarm '" + id + "': " + keys[a] + " must be in (0, 10] (value '" +
                                  std::to_string(size[a]) + "')");
    }
  }
  Body b;
  b.name = part == "FalseAlarm" ? "false_alarm:" + id : "false_alarm:" + part + ":" + id;
  Geom g;
  g.name = b.name + "/volume";
  g.type = "box";
  g.size = {size.x() / 2, size.y() / 2, size.z() / 2};
  g.pos = Eigen::Vector3d(0, 0, size.z() / 2);
  // Not transparent: MuJoCo's rays ignore geoms of alpha 0. Group 3 keeps it unrendered.
  g.rgba = Eigen::Vector4d(1, 0, 1, 0.5);
  g.group = 3;
  g.contype = 0;
  g.conaffinity = 0;
  b.geoms.push_back(g);
  return b;
}

bool IsFalseAlarmBody(const std::string& body_name) { return body_name.rfind("false_alarm:", 0) == 0; }

}  // namespace mjr::scenes
