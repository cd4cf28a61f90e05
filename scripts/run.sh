#!/usr/bin/env bash
# The README's main command: installs, builds, and opens uscal-studio on its embedded demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
exec build/app/uscal-studio --demo "$@"
