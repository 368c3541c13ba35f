#!/usr/bin/env bash
# Sets up, builds, and runs the main job: renders the built-in default scene with its
# ground-truth labels into out/default/frame/, then runs the default scenario headless
# (office patrol: camera, laser, odometry, the VictimSensor and vision with every shipped
# cascade) into out/default/run/, checks its expectations, and prints the path of its
# report. Exits 3 when an expectation fails (docs/ci.md).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target mjrescue
export EGL_PLATFORM="${EGL_PLATFORM:-surfaceless}"
./build/apps/mjrescue render scenes/builtin/default.xml --camera robot --out out/default/frame
./build/apps/mjrescue run scenes/scenarios/office_patrol.yaml --out out/default/run
echo "Report: $(pwd)/out/default/run/report.html"
