#!/usr/bin/env bash
# Sets up, builds, and runs the main job on the built-in default scene: renders it from the
# robot camera and writes images and ground-truth labels to out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target mjrescue
./build/apps/mjrescue render scenes/builtin/default.xml --camera robot --out out/default
