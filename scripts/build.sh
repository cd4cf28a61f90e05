#!/usr/bin/env bash
# Configures and builds Release with CMake + Ninja into build/ (after installing packages).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DUSCAL_WARNINGS_AS_ERRORS=ON
cmake --build build -j "$(nproc)"
