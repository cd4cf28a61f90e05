#!/usr/bin/env bash
# The README's test command: installs every package, builds, runs the whole suite.
# GUI tests need a display: the suite runs under xvfb-run. Extra arguments go to ctest
# (e.g. scripts/test.sh -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# pyigtl (PyPI) is the independent OpenIGTLink peer of the device tests, SimpleITK the
# independent reader of the .tfm/.h5 files for 3D Slicer; their tests skip with a message when
# they cannot be installed (no network).
for module in pyigtl SimpleITK; do
  if ! build/.venv/bin/python3 -c "import $module" 2>/dev/null; then
    { [ -x build/.venv/bin/pip ] || python3 -m venv build/.venv; } &&
      build/.venv/bin/pip install --quiet "$module" ||
      echo "test: could not install $module into build/.venv; its tests will skip"
  fi
done
cd build
xvfb-run -a -s "-screen 0 1600x1200x24" ctest --output-on-failure -j "$(nproc)" "$@"
