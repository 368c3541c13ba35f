#pragma once
// USARSim's false-alarm volumes (../shared/reference/victim_sensor.md): invisible boxes that
// cameras do not see and the laser passes through, which the VictimSensor's rays hit and
// report, with a distance-dependent probability, as a victim part. A scenario places them
// as objects of kind "false_alarm":
//   - {kind: false_alarm, variant: Head, id: fa1, pose: {x: 2, y: 1, z: 0.8},
//      params: {size_x_m: 0.3, size_y_m: 0.3, size_z_m: 0.3}}
// The body is "false_alarm:<variant>:<id>" (reported as that part name) or, for the variant
// "FalseAlarm", "false_alarm:<id>" (reported as "FalseAlarm"); its one box geom is in
// MuJoCo's group 3 (not rendered) and collides with nothing. It is not transparent: MuJoCo's
// rays pass through geoms of alpha 0, and the VictimSensor's must hit it.

#include <string>
#include <vector>

#include "scenes/asset_factory.h"
#include "scenes/mjcf.h"

namespace mjr::scenes {

/// The part names a false-alarm volume can report: "FalseAlarm" (the default), "Head",
/// "Arm", "Hand", "Chest", "Pelvis", "Leg", "Foot".
std::vector<std::string> FalseAlarmParts();

/// The volume's body, its origin at the bottom centre of the box (so that `pose: z` is the
/// height of its underside). params: size_x_m, size_y_m, size_z_m (full edge lengths,
/// metres, in (0, 10], default 0.3 each). Throws std::invalid_argument for a bad size.
Body MakeFalseAlarm(const std::string& id, const AssetOptions& options);

/// Geoms of the volumes in a model are skipped by the laser: true for a body named
/// "false_alarm:...".
bool IsFalseAlarmBody(const std::string& body_name);

}  // namespace mjr::scenes
