#!/usr/bin/env bash
# README command (a): install the packages, build in Release, and run the main job -
# the workstation on the built-in example session; with no display, the same session
# headless, writing its figures and data to the folder it prints.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
build_dir="$(cat "$here/.last-build-dir")"
exec "$build_dir/bin/spinscape" "$@"
