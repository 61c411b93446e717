#!/usr/bin/env bash
# Times `kingen check` and `kingen generate` (default outputs) on big synthetic specs, the table of README's
# "Performance": chain N (N frames in series, each Rz/Ry(q_i) Tx(0.1)), tip N (one frame through N joints),
# siblings N (N frames on world, a joint each), fixed N (Rz(q1), then N fixed Tx(0.1) frames in series),
# factors N (one frame: Rz(q1), then N - 1 fixed translations).
# Usage: scripts/bench_scale.sh [N...] (default 10 100 1000 10000), with the kingen of build/ (or $KINGEN).
# Each run is stopped after $KINGEN_SCALE_LIMIT seconds (default 60). Measures, never asserts.
set -euo pipefail
cd "$(dirname "$0")/.."
kingen=${KINGEN:-build/generator/kingen}
limit=${KINGEN_SCALE_LIMIT:-60}
[ -x "$kingen" ] || { echo "build kingen first (cmake --build build --target kingen)" >&2; exit 1; }
[ $# -gt 0 ] || set -- 10 100 1000 10000
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

joints() {
    echo "joints:"
    for ((i = 1; i <= $1; ++i)); do echo "  - { name: q$i, type: revolute }"; done
}
spec() {  # spec SHAPE N: the spec on stdout
    local shape=$1 n=$2 i
    echo "kingen: 1"
    echo "name: big"
    case $shape in
    chain)
        joints "$n"; echo "frames:"
        for ((i = 1; i <= n; ++i)); do
            local parent=world axis=y
            ((i > 1)) && parent=f$((i - 1))
            ((i % 2)) && axis=z
            echo "  - { name: f$i, parent: $parent, transform: \"R$axis(q$i) Tx(0.1)\" }"
        done ;;
    tip)
        joints "$n"; echo "frames:"
        local transform=""
        for ((i = 1; i <= n; ++i)); do ((i % 2)) && transform+=" Rz(q$i) Tx(0.1)" || transform+=" Ry(q$i) Tx(0.1)"; done
        echo "  - { name: tip, parent: world, transform: \"${transform# }\" }" ;;
    siblings)
        joints "$n"; echo "frames:"
        for ((i = 1; i <= n; ++i)); do echo "  - { name: f$i, parent: world, transform: \"Rz(q$i) Tx(0.1)\" }"; done ;;
    fixed)
        joints 1; echo "frames:"
        echo "  - { name: f0, parent: world, transform: \"Rz(q1)\" }"
        for ((i = 1; i <= n; ++i)); do echo "  - { name: f$i, parent: f$((i - 1)), transform: \"Tx(0.1)\" }"; done ;;
    factors)
        joints 1; echo "frames:"
        local transform="Rz(q1)"
        for ((i = 2; i <= n; ++i)); do ((i % 2)) && transform+=" Tx(0.001)" || transform+=" Ty(0.001)"; done
        echo "  - { name: tip, parent: world, transform: \"$transform\" }" ;;
    esac
}
# measure ARGS...: "seconds s, peak memory" of kingen ARGS, or "> limit s" when it was stopped.
measure() {
    local code=0
    /usr/bin/time -f "%e %M" -o "$work/time" timeout "$limit" "$kingen" "$@" >/dev/null 2>"$work/stderr" || code=$?
    if [ "$code" -eq 124 ]; then echo "> $limit s"; return; fi
    [ "$code" -eq 0 ] || { cat "$work/stderr" >&2; echo "failed"; return; }
    read -r seconds kb <"$work/time"
    echo "$seconds s, $((kb / 1024)) MB"
}

printf '%-8s %-9s %-20s %-20s %s\n' N shape check generate "header"
for n in "$@"; do
    for shape in chain tip siblings fixed factors; do
        spec "$shape" "$n" >"$work/big.yaml"
        checked=$(measure check "$work/big.yaml")
        rm -f "$work/big.hpp"
        generated=$(measure generate "$work/big.yaml" -o "$work")
        size=$( [ -f "$work/big.hpp" ] && echo "$(($(stat -c %s "$work/big.hpp") / 1024)) kB" || echo "-")
        printf '%-8s %-9s %-20s %-20s %s\n' "$n" "$shape" "$checked" "$generated" "$size"
    done
done
