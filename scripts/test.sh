#!/usr/bin/env bash
# The README's test command: installs every package, builds, runs the whole suite.
# GUI tests need a display: the suite runs under xvfb-run. Extra arguments go to ctest
# (e.g. scripts/test.sh -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# pyigtl (PyPI) is the independent OpenIGTLink peer of the device tests; they skip with a
# message when it cannot be installed (no network).
if ! build/.venv/bin/python3 -c "import pyigtl" 2>/dev/null; then
  python3 -m venv build/.venv && build/.venv/bin/pip install --quiet pyigtl ||
    echo "test: could not install pyigtl into build/.venv; its tests will skip"
fi
cd build
xvfb-run -a -s "-screen 0 1600x1200x24" ctest --output-on-failure -j "$(nproc)" "$@"
