#!/usr/bin/env bash
# README command (b): install the packages, build (warnings are errors), and run the whole
# test suite through ctest: core, render (headless, no DISPLAY), cli and gui (under Xvfb).
# Usage: scripts/test.sh [--sanitize] [ctest options...]
#   --sanitize   the same suite on the ASan + UBSan build (build-asan/, about 30 min more)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_flags=(--werror)
if [[ "${1:-}" == "--sanitize" ]]; then
  build_flags+=(--sanitize)
  shift
fi
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh" "${build_flags[@]}"
build_dir="$(cat "$here/.last-build-dir")"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" "$@"
