#!/usr/bin/env bash
# Writes the pictures README.md shows, made by kingen (the kingen of $KINGEN, default build/generator/kingen), into the
# directory given (docs/ by scripts/regenerate.sh; a scratch directory by the freshness test, which compares).
set -euo pipefail
cd "$(dirname "$0")/.."
kingen=${KINGEN:-build/generator/kingen}
out=${1:?usage: scripts/docs_pictures.sh DIR}
mkdir -p "$out"
# The UR5 upright (q2 = -pi/2, q3 = pi/2, q4 = -pi/2, q5 = -pi/2) and turned, overlaid.
"$kingen" draw specs/ur5.yaml --q 0,-1.5708,1.5708,-1.5708,-1.5708,0 --q 0.9,-1.1,1.3,-1.8,-1.57,0.4 -o "$out/ur5.svg" >/dev/null
