#pragma once
// A minimal robot following sim/robot.h's naming convention, in a world with a floor, for
// sim and sensor tests. `extra` is inserted into the worldbody.

#include <string>

namespace mjr::testing {

inline std::string RobotWorldXml(const std::string& extra) {
  return R"(<mujoco>
  <visual><global offwidth="400" offheight="300"/></visual>
  <worldbody>
    <geom name="floor" type="plane" size="30 30 0.1"/>
    <body name="robot:r1">
      <freejoint name="r1/root"/>
      <geom name="r1/hull" type="box" size="0.3 0.25 0.12" pos="0 0 0.12"/>
      <site name="r1/laser" pos="0.25 0 0.32"/>
      <body name="r1_pan" pos="0.15 0 0.45">
        <joint name="r1/pan" type="hinge" axis="0 0 1"/>
        <geom type="sphere" size="0.02" contype="0" conaffinity="0"/>
        <body name="r1_tilt" pos="0.05 0 0.05">
          <joint name="r1/tilt" type="hinge" axis="0 1 0"/>
          <camera name="r1/camera" xyaxes="0 -1 0 0 0 1" fovy="34.5"/>
          <geom type="sphere" size="0.03" contype="0" conaffinity="0"/>
        </body>
      </body>
    </body>
)" + extra +
         R"(
  </worldbody>
</mujoco>)";
}

}  // namespace mjr::testing
