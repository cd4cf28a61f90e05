#!/usr/bin/env bash
# Installs every Debian 12 package uscal needs. Non-interactive and idempotent:
# apt-get only installs what is missing. Run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev
  # numerical core
  libeigen3-dev libceres-dev zlib1g-dev
  # ITK .h5 transform files (3D Slicer's default transform format)
  libhdf5-dev
  # image processing, frame grabbing
  libopencv-dev
  # small well-kept libraries (see docs/dependencies.md)
  libpugixml-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  # devices
  libhidapi-dev libopenigtlink-dev
  # GUI: Qt6 and VTK without its Qt5 module (shared/docs/vtk-qt6.md)
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev libvtk9-dev libgl1-mesa-dri
  # tests
  libgtest-dev libgmock-dev xvfb xauth xdotool python3 python3-venv desktop-file-utils
  # docs: the state machines' pictures (dot -Tsvg docs/state-machines/NAME.dot)
  graphviz
  # the icon's PNG from its SVG (resources/icons/render_png.sh)
  librsvg2-bin
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
