#include "sensor/sensor_registry.h"

#include <set>
#include <stdexcept>

#include "common/yaml_reader.h"
#include "scenes/scenario.h"
#include "sensor/camera_sensor.h"
#include "sensor/laser.h"
#include "sensor/odometry.h"
#include "sensor/victim_sensor.h"
#include "sensor/vision_sensor.h"

namespace mjr::sensor {
namespace {

std::invalid_argument UnknownType(const std::string& type) {
  return std::invalid_argument("unknown sensor type '" + type + "' (known: " + SensorTypeNames() +
                               ")");
}

}  // namespace

const std::vector<SensorType>& SensorTypes() {
  static const std::vector<SensorType> kTypes = {
      CameraSensorType(),
      VisionSensorType(),  // after the camera: it takes the frame the camera just published
      LaserSensorType(),
      VictimSensorType(),
      OdometrySensorType(),
  };
  return kTypes;
}

const SensorType* FindSensorType(const std::string& name) {
  for (const SensorType& t : SensorTypes()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

std::string SensorTypeNames() {
  std::string out;
  for (const SensorType& t : SensorTypes()) out += (out.empty() ? "" : ", ") + t.name;
  return out;
}

void SensorSettings::Set(const std::string& type, SensorOptions options) {
  if (!FindSensorType(type)) {
    throw UnknownType(type);
  }
  options_[type] = std::move(options);
}

SensorOptions SensorSettings::Options(const std::string& type) const {
  const auto it = options_.find(type);
  if (it != options_.end()) return it->second;
  const SensorType* t = FindSensorType(type);
  if (!t) throw UnknownType(type);
  return t->defaults();
}

SensorSettings ParseSensors(const YAML::Node& sensors, const std::string& file) {
  SensorSettings settings;
  if (!sensors.IsDefined() || sensors.IsNull()) return settings;
  if (sensors.IsSequence() && sensors.size() == 0) return settings;  // "sensors: []"
  const YamlReader reader = YamlReader::Throwing<scenes::ScenarioError>(file);
  std::set<std::string> names;
  for (const SensorType& t : SensorTypes()) names.insert(t.name);
  reader.CheckMap(sensors, names, {}, "sensors");
  for (const SensorType& t : SensorTypes()) {
    const YAML::Node node = sensors[t.name];
    if (node.IsDefined()) settings.Set(t.name, t.parse(reader, node));
  }
  return settings;
}

void CheckRobotSensors(const scenes::RobotConfig& robot) {
  if (!robot.sensors) return;
  for (size_t i = 0; i < robot.sensors->size(); ++i) {
    const std::string& type = (*robot.sensors)[i];
    if (FindSensorType(type)) continue;
    const std::string where = i < robot.sensor_wheres.size() ? robot.sensor_wheres[i] : robot.where;
    throw scenes::ScenarioError(where + ": unknown sensor type (known: " + SensorTypeNames() +
                                ") (value '" + type + "')");
  }
}

std::vector<std::string> MountedSensors(const scenes::RobotConfig& robot,
                                        const SensorSettings& settings) {
  std::vector<std::string> out;
  for (const SensorType& t : SensorTypes()) {
    bool mounted = settings.Has(t.name);
    // A robot's own list picks sensors (with default options where not configured).
    if (robot.sensors) {
      mounted = false;
      for (const auto& listed : *robot.sensors) mounted = mounted || listed == t.name;
    }
    if (mounted) out.push_back(t.name);
  }
  return out;
}

}  // namespace mjr::sensor
