#!/bin/sh
# Remakes docs/contact-sheets/*.png: a dozen frames of each simulated phantom (docs/simulation.md).
# Usage: resources/demo/make_contact_sheets.sh [path/to/uscal]   (run from the repository root)
set -eu
USCAL=${1:-build/app/uscal}
OUT=docs/contact-sheets
mkdir -p "$OUT"
for phantom in cross-wire three-wire single-wall cambridge pointer; do
  "$USCAL" simulate --phantom "$phantom" --frames 48 --contact-sheet "$OUT/$phantom.png"
done
"$USCAL" simulate --phantom wire --phantom-def resources/phantoms/n-wire.json --frames 48 \
  --contact-sheet "$OUT/n-wire.png"
"$USCAL" simulate --phantom cambridge --probe curvilinear --frames 48 \
  --contact-sheet "$OUT/cambridge-curvilinear.png"
"$USCAL" simulate --phantom single-wall --probe curvilinear --frames 48 \
  --contact-sheet "$OUT/single-wall-curvilinear.png"
