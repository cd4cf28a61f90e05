#!/usr/bin/env bash
# The README's test command: installs every package, builds, runs the whole suite.
# GUI tests need a display: the suite runs under xvfb-run. Extra arguments go to ctest
# (e.g. scripts/test.sh -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
xvfb-run -a -s "-screen 0 1600x1200x24" ctest --output-on-failure -j "$(nproc)" "$@"
