#!/usr/bin/env bash
# README command (b): install the packages, build (warnings are errors), and run the whole
# test suite through ctest: core, render (headless, no DISPLAY), cli and gui (under Xvfb).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh" --werror
build_dir="$(cat "$here/.last-build-dir")"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" "$@"
