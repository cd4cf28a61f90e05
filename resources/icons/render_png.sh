#!/usr/bin/env bash
# Renders uscal.png (256 x 256: the hicolor theme's size and the studio's window icon) from
# uscal.svg. The PNG is committed so that neither the build nor the running studio needs an
# SVG renderer; run this after editing the SVG (rsvg-convert: Debian package librsvg2-bin).
set -euo pipefail
cd "$(dirname "$0")"
rsvg-convert --width 256 --height 256 uscal.svg --output uscal.png
