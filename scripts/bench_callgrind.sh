#!/usr/bin/env bash
# Instructions per configuration under callgrind for the bench/ contenders (generated kernels, scalar and --simd,
# the --simd batch functions, KDL, runtime, n × sincos), per solve for the closed-form IK kernels and their floors,
# then generation time and operation counts of synthetic chains of 6 ... 96 joints with alternating axes.
#   BUILD=dir (default build/) is configured as a Release build if it is not one yet.
#   CALLS=n (default 4096): each contender runs n and 2n calls; per call = (I(2n) − I(n)) / n − the driver loop's.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build}
calls=${CALLS:-4096}
command -v valgrind >/dev/null || { echo "valgrind is needed (apt-get install valgrind)" >&2; exit 1; }
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target kingen kingen_callgrind_driver kingen_ik_callgrind_driver >/dev/null
kingen=$build/generator/kingen

instructions() {  # DRIVER KERNEL CALLS -> instructions of the whole run
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" "$2" "$3" 2>&1 >/dev/null |
        sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
per_call() {  # DRIVER KERNEL -> instructions per call, loop included
    local one two
    one=$(instructions "$1" "$2" "$calls")
    two=$(instructions "$1" "$2" $((2 * calls)))
    echo $(((two - one) / calls))
}
table() {  # DRIVER UNIT: every kernel of the driver, per UNIT, with its ratio to its robot's floor (listed first)
    local baseline kernel units n floor
    baseline=$(per_call "$1" baseline)
    echo "callgrind: instructions per $2, the driver loop's $baseline subtracted (every output written to memory)"
    printf '%-44s %8s %8s\n' kernel instr /floor
    for kernel in $("$1" --list 0); do
        units=$("$1" "$kernel" 0)  # per call: a batch call evaluates several
        n=$((($(per_call "$1" "$kernel") - baseline) / units))
        [ "$kernel" != "${kernel%_floor}" ] && floor=$n
        printf '%-44s %8d %8s\n' "$kernel" "$n" "$(awk -v a="$n" -v b="$floor" 'BEGIN { printf "%.2f", a / b }')"
    done
}

table "$build/bench/kingen_callgrind_driver" configuration
echo
table "$build/bench/kingen_ik_callgrind_driver" "IK solve (room for one solution per branch)"

# Synthetic chains: one frame 'tip' through n revolute joints about z, y, z, y, ... with links of 0.1 along x.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo
echo "synthetic chains: kingen generate (all kernels of one tip frame with its Jacobian) and kingen stats"
printf '%6s %10s | %-28s | %s\n' joints generate "pose_tip (mul add sincos tmp)" "pose_and_jacobian_tip"
for n in 6 12 24 48 96; do
    spec=$work/chain$n.yaml
    {
        echo "kingen: 1"
        echo "name: chain$n"
        echo "joints:"
        for ((i = 1; i <= n; i++)); do echo "  - { name: q$i, type: revolute }"; done
        transform=""
        for ((i = 1; i <= n; i++)); do
            axis=$([ $((i % 2)) -eq 1 ] && echo z || echo y)
            transform+="R$axis(q$i) Tx(0.1) "
        done
        echo "frames:"
        echo "  - { name: tip, parent: world, transform: \"${transform% }\" }"
        echo "outputs:"
        echo "  - { jacobian: tip }"
    } >"$spec"
    start=$(date +%s.%N)
    "$kingen" generate "$spec" -o "$work" >/dev/null
    seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f s", b - a }')
    row() { "$kingen" stats "$spec" | awk -v k="$1" '$1 == k { printf "%6d %6d %6d %6d", $3, $2, $5, $11 }'; }
    printf '%6d %10s | %-28s | %s\n' "$n" "$seconds" "$(row pose_tip)" "$(row pose_and_jacobian_tip)"
done
