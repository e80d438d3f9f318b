#!/usr/bin/env bash
# Installs the Debian 12 packages archcollage needs that are missing.
# Nothing happens when all are present; uses sudo when not root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglfw3-dev libglm-dev libassimp-dev libcgal-dev libstb-dev libimgui-dev
  libsqlite3-dev libssl-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
  libeigen3-dev libnanoflann-dev libfaiss-dev
  xvfb xauth x11-utils xdotool
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
