#pragma once
// Procedural human victims: a body of separately named part geoms and a textured head.
//
// Parts (geom names, as sim/labels.h reads them): head, chest, pelvis, upper_arm_left,
// upper_arm_right, lower_arm_left, lower_arm_right, hand_left, hand_right, thigh_left,
// thigh_right, calf_left, calf_right, foot_left, foot_right. The head is a mesh geom with
// a painted face texture inside its own child body "victim_<id>_head_frame" (no ':', so
// it is not a labelled instance of its own) whose +x is the direction the face looks and
// +z the top of the head. Cap visors and helmets are further geoms of that body, named
// "<victim>/<piece>/head" so that they belong to the head part.

#include <string>
#include <vector>

#include "common/random.h"
#include "scenes/asset_factory.h"
#include "scenes/mjcf.h"

namespace mjr::scenes {

/// The victim part names, in a fixed order.
const std::vector<std::string>& VictimPartNames();

/// Victim postures: "standing", "sitting", "kneeling", "lying_back", "lying_front",
/// "lying_side", "buried" (lying on the front under rubble, head and one arm out; the
/// rubble is a nested labelled body "rubble:<id>_cover", so it occludes the victim and is
/// not part of the victim's instance).
const std::vector<std::string>& VictimPostures();

/// Builds the victim "victim:<id>" (see MakeAsset). Options: variant = posture ("" =
/// random), head_yaw_deg, head_pitch_deg, params "height_m" (1.5-1.95; drawn when
/// absent). Throws std::invalid_argument for an unknown posture or a height out of range.
Body MakeVictim(MjcfDocument& doc, const std::string& id, Rng& rng, const AssetOptions& options);

}  // namespace mjr::scenes
