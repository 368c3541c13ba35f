#!/usr/bin/env bash
# Sets up, builds, and runs the main job: renders the built-in default scene with its
# ground-truth labels into out/default/frame/, then runs the default scenario headless
# (office patrol: camera, laser, odometry and VictimSensor) into out/default/run/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target mjrescue
./build/apps/mjrescue render scenes/builtin/default.xml --camera robot --out out/default/frame
./build/apps/mjrescue run scenes/scenarios/office_patrol.yaml --out out/default/run
