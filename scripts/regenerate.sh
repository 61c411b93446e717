#!/usr/bin/env bash
# Regenerates generated/ (C++ and C) from every spec in specs/, and the pictures in docs/ (scripts/docs_pictures.sh),
# with the kingen built in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
kingen=${KINGEN:-build/generator/kingen}
[ -x "$kingen" ] || { echo "build kingen first (scripts/test.sh or cmake --build build --target kingen)" >&2; exit 1; }
rm -f generated/*.hpp generated/*.h
for spec in specs/*.yaml; do
  "$kingen" generate "$spec" -o generated
  "$kingen" generate "$spec" -o generated --lang c
done
KINGEN="$kingen" scripts/docs_pictures.sh docs
