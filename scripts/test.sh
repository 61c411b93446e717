#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite, then tests the installed
# package from a controller project's side (scripts/test_package.sh), runs kingen under the sanitizers
# (scripts/test_sanitizers.sh) and fuzzes its front ends on a fixed set of inputs (scripts/fuzz.sh). Builds in build/ (or
# $KINGEN_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${KINGEN_BUILD_DIR:-build}
scripts/setup.sh
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)"
scripts/test_package.sh "$build"
scripts/test_sanitizers.sh
scripts/fuzz.sh
