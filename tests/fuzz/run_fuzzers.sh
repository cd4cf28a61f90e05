#!/usr/bin/env bash
# Runs each fuzz target for SECONDS (default 600), one after the other (one core each: others
# need the machine), from the seed corpus of make_seed_corpus.py, and prints the executions.
# Exits 1 when a run found something, so a short run (SECONDS=10) can be a CI step.
# Usage: tests/fuzz/run_fuzzers.sh BUILD_DIR [SECONDS] [TARGET...]
set -euo pipefail
build=$1
seconds=${2:-600}
shift $(( $# >= 2 ? 2 : 1 ))
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(sequence_metafile points_csv lines_csv phantom_json igstk_xml
  plus_transform itk_tfm poses_csv distances_csv text_input igtl_stream)
here=$(cd "$(dirname "$0")" && pwd)
python3 "$here/make_seed_corpus.py" "$build/corpus-seed"
mkdir -p "$build/fuzz-logs" "$build/fuzz-artifacts" /dev/shm/uscal-fuzz
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/fuzz-artifacts/$t"
  stamp="$build/fuzz-logs/$t.start"
  touch "$stamp"
  # The metafile target writes each input to a file: keep those in memory.
  TMPDIR=/dev/shm/uscal-fuzz "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=8192 \
    -timeout=10 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t/" \
    "$build/corpus/$t" "$build/corpus-seed/$t" > "$build/fuzz-logs/$t.log" 2>&1 || true
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$build/fuzz-logs/$t.log" | awk '{print $2}')
  # Only this run's findings; earlier ones stay in the folder (and in tests/core/io/regressions).
  found=$(find "$build/fuzz-artifacts/$t" -type f -newer "$stamp" | wc -l)
  echo "$t: ${runs:-?} executions in ${seconds} s, ${found} artifacts"
  total_found=$(( ${total_found:-0} + found ))
done
[ "${total_found:-0}" -eq 0 ]
