#!/usr/bin/env bash
# Runs the Google Benchmark programs of a build (default: the last scripts/build.sh one).
# Usage: scripts/bench.sh [--all] [extra benchmark flags]
#   --all  also the long ones (the 200 x 200 ALFLEX basin grid takes minutes)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SPINSCAPE_BUILD_DIR:-$(cat "$here/.last-build-dir" 2>/dev/null || echo "$here/build")}"
filter=(--benchmark_filter='-.*Basin200.*')
if [[ "${1:-}" == "--all" ]]; then filter=(); shift; fi
for program in "$build_dir"/tests/bench/bench_* "$build_dir"/tests/render/bench/bench_render \
               "$build_dir"/tests/gui/bench_gui_*; do
  [[ -x "$program" ]] || continue
  echo "== $(basename "$program")"
  env -u DISPLAY "$program" "${filter[@]}" "$@"
done
