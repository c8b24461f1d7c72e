#!/usr/bin/env bash
# Installs the Debian packages HandDrive builds and tests with, and nothing else.
# Unattended (CI has no terminal) and silent when everything is already there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libbullet-dev libglfw3-dev libglm-dev libopencv-dev opencv-data opencv-doc libtinygltf-dev
  nlohmann-json3-dev libcli11-dev libstb-dev libepoxy-dev libegl-dev libgl-dev libopengl-dev libgles-dev
  libgl1-mesa-dri libegl-mesa0 xvfb xauth
  libgtest-dev libgmock-dev libimgui-dev
  liblo-dev liblo-tools
  clang-19 libclang-rt-19-dev
)

missing=()
for p in "${packages[@]}"; do
  # dpkg-query prints "install ok installed" only for a fully installed package.
  if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]]; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
