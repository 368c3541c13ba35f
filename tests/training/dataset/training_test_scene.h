#pragma once
// A small labelled scene for the training tests: a walled 8 m x 8 m room with an upright
// victim (head in a child body whose +x is the face direction), a victim lying down, a
// chair and a potted plant, plus a test configuration that uses it, and a quiet generate.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/test_support.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/dataset_generator.h"

namespace mjr::testing {

inline const char* kTrainingSceneXml = R"(
<mujoco model="training_test">
  <visual><global offwidth="800" offheight="600"/><map znear="0.01" zfar="50"/></visual>
  <statistic extent="5"/>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.5 0.5 0.45" rgb2="0.4 0.4 0.38" width="64" height="64"/>
    <material name="floor" texture="grid" texrepeat="8 8"/>
    <material name="wall" rgba="0.7 0.68 0.62 1"/>
    <material name="skin" rgba="0.85 0.67 0.55 1"/>
    <material name="cloth" rgba="0.2 0.3 0.6 1"/>
    <material name="wood" rgba="0.55 0.36 0.2 1"/>
    <material name="leaf" rgba="0.15 0.45 0.12 1"/>
  </asset>
  <worldbody>
    <light name="top" pos="0 0 3" dir="0 0 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" size="4 4 0.1" material="floor"/>
    <geom name="wall_n" type="box" pos="0 4 1" size="4 0.05 1" material="wall"/>
    <geom name="wall_s" type="box" pos="0 -4 1" size="4 0.05 1" material="wall"/>
    <geom name="wall_e" type="box" pos="4 0 1" size="0.05 4 1" material="wall"/>
    <geom name="wall_w" type="box" pos="-4 0 1" size="0.05 4 1" material="wall"/>
    <body name="victim:1" pos="1.5 0 0" euler="0 0 180">
      <geom name="victim:1/torso" type="box" pos="0 0 1.0" size="0.1 0.18 0.35" material="cloth"/>
      <geom name="victim:1/legs" type="box" pos="0 0 0.33" size="0.1 0.14 0.32" material="cloth"/>
      <geom name="victim:1/hand_left" type="sphere" pos="0 0.26 0.75" size="0.06" material="skin"/>
      <geom name="victim:1/hand_right" type="sphere" pos="0 -0.26 0.75" size="0.06" material="skin"/>
      <body name="neck" pos="0 0 1.48">
        <geom name="victim:1/head" type="sphere" size="0.12" material="skin"/>
      </body>
    </body>
    <body name="victim:2" pos="-1.5 1.5 0">
      <geom name="victim:2/body" type="box" pos="0 0 0.12" size="0.7 0.18 0.12" material="cloth"/>
      <body name="neck2" pos="0.85 0 0.13" euler="0 -90 0">
        <geom name="victim:2/head" type="sphere" size="0.12" material="skin"/>
      </body>
    </body>
    <body name="chair:1" pos="-1.5 -1.5 0" euler="0 0 30">
      <geom name="chair:1/seat" type="box" pos="0 0 0.45" size="0.22 0.22 0.025" material="wood"/>
      <geom name="chair:1/back" type="box" pos="0.2 0 0.75" size="0.02 0.22 0.27" material="wood"/>
      <geom type="box" pos="0.19 0.19 0.22" size="0.02 0.02 0.22" material="wood"/>
      <geom type="box" pos="0.19 -0.19 0.22" size="0.02 0.02 0.22" material="wood"/>
      <geom type="box" pos="-0.19 0.19 0.22" size="0.02 0.02 0.22" material="wood"/>
      <geom type="box" pos="-0.19 -0.19 0.22" size="0.02 0.02 0.22" material="wood"/>
    </body>
    <body name="plant:1" pos="1.5 -2 0">
      <geom name="plant:1/pot" type="cylinder" pos="0 0 0.15" size="0.14 0.15" material="wood"/>
      <geom name="plant:1/foliage" type="ellipsoid" pos="0 0 0.6" size="0.25 0.25 0.35" material="leaf"/>
    </body>
  </worldbody>
</mujoco>
)";

/// A configuration over the test scene (file "room.xml" next to it), one small count per
/// class. `extra` is appended (e.g. a negatives_dir line).
inline std::string TrainingTestConfig(const std::string& extra = "") {
  return "name: test\n"
         "image: {width: 200, height: 150, fovy_deg: 50}\n"
         "worlds: [room.xml]\n"
         "classes:\n"
         "  face_frontal: {positives: 2, negatives: 1}\n"
         "  face_left: {positives: 1}\n"
         "  face_lying: {positives: 1}\n"
         "  hand: {positives: 1}\n"
         "  chair: {positives: 1, negatives: 1}\n"
         "  plant: {positives: 1}\n"
         "  victim: {positives: 1}\n"
         "viewpoint: {images_per_scene: 3, max_attempts: 200}\n"
         "filters: {min_box_px: 16, min_visible_fraction: 0.9, max_truncation: 0.0}\n" +
         extra;
}

/// Writes room.xml and config.yaml into `dir`; returns the config path.
inline std::filesystem::path WriteTrainingTestFiles(const std::filesystem::path& dir,
                                                    const std::string& extra = "") {
  std::ofstream(dir / "room.xml") << kTrainingSceneXml;
  std::ofstream(dir / "config.yaml") << TrainingTestConfig(extra);
  return dir / "config.yaml";
}

/// Generates the dataset of the configuration `config` into `out` under `seed`, with no
/// progress output (on the test GL context).
inline void GenerateQuietly(const std::filesystem::path& config, const std::filesystem::path& out,
                            uint64_t seed) {
  Gl();
  training::GenerateOptions g;
  g.out = out;
  g.seed = seed;
  g.progress = nullptr;
  training::GenerateDataset(training::LoadDatasetConfig(config), g);
}

}  // namespace mjr::testing
