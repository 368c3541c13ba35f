#!/usr/bin/env bash
# Installs exactly the Debian 12 packages mjrescue builds and runs with.
# Idempotent: when everything is present it prints nothing and exits 0.
# --with-slurm also installs Slurm and munge, for scripts/slurm_local.sh (docs/slurm.md).
set -euo pipefail

WITH_SLURM=0
for arg in "$@"; do
  case "$arg" in
    --with-slurm) WITH_SLURM=1 ;;
    *) echo "usage: scripts/setup.sh [--with-slurm]" >&2; exit 2 ;;
  esac
done

PACKAGES=(
  build-essential cmake pkg-config
  libmujoco-dev libmujoco-samples libqhull-dev
  libegl-dev libopengl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libopencv-dev opencv-data libeigen3-dev libassimp-dev libtbb-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev
  libplplot-dev
  python3 chromium
)
if [ "$WITH_SLURM" -eq 1 ]; then PACKAGES+=(slurm-wlm munge); fi

# kubectl checks the sweep's Kubernetes manifest: Debian's kubernetes-client, unless some
# other kubectl is installed already (its package would conflict).
if ! command -v kubectl >/dev/null 2>&1; then PACKAGES+=(kubernetes-client); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
