#!/usr/bin/env bash
# The main job on a bundled spec: validate the tower crane, print its symbolic transforms, generate its C++ kernels.
set -euo pipefail
cd "$(dirname "$0")/.."
spec=${1:-specs/tower_crane.yaml}
scripts/setup.sh --target kingen
build/generator/kingen check "$spec"
echo
build/generator/kingen print "$spec" --abbrev
echo
build/generator/kingen generate "$spec" -o build/demo
