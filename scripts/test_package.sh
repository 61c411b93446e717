#!/usr/bin/env bash
# Tests kingen as a controller project uses it, from a finished build (default build/, or $1):
#  1. installs it into a temporary prefix;
#  2. configures, builds and tests examples/ur5_controller against that prefix alone, as its own project
#     (find_package(kingen), kingen_add_kinematics with and without SIMD, kingen::runtime), and runs it;
#  3. checks that the kernels are regenerated when the spec or the installed kingen changes, and that a
#     build with nothing changed does nothing;
#  4. renames a generated header in tests/package/rename and checks that the old one is gone: a consumer still
#     including it fails to compile;
#  5. builds the UR5's Python module in tests/package/python (kingen_add_kinematics PYTHON), installs it into a
#     second prefix and imports it from there in a fresh interpreter;
#  6. configures examples/subproject (kingen through add_subdirectory) and checks its build plan (building
#     it would build kingen a second time).
# Exits non-zero at the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=$(realpath "${1:-${KINGEN_BUILD_DIR:-build}}")
work=$(mktemp -d "${TMPDIR:-/tmp}/kingen-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "test_package: FAILED: $*" >&2; exit 1; }

echo "== install into $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in bin/kingen lib/cmake/kingen/kingenConfig.cmake lib/cmake/kingen/kingenConfigVersion.cmake \
         lib/cmake/kingen/kingenTargets.cmake lib/cmake/kingen/KingenGenerate.cmake \
         include/kingen/rt/ik.hpp lib/libkingen_runtime.a; do
  [ -e "$prefix/$f" ] || fail "the install lacks $f"
done
"$prefix/bin/kingen" --help >/dev/null || fail "the installed kingen does not run"

echo "== examples/ur5_controller against the installed package"
cp specs/ur5.yaml "$work/ur5.yaml"  # a copy of the spec, so that step 3 can touch it
ext=$work/ur5_controller
cmake -S examples/ur5_controller -B "$ext" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DUR5_SPEC="$work/ur5.yaml" \
      >"$work/configure.log" || { cat "$work/configure.log"; fail "configuring the example"; }
grep -qx "kingen_DIR:PATH=$prefix/lib/cmake/kingen" "$ext/CMakeCache.txt" ||
  fail "find_package(kingen) did not find the package in $prefix: $(grep kingen_DIR "$ext/CMakeCache.txt")"
cmake --build "$ext" --parallel "$(nproc)" >"$work/build.log" || { cat "$work/build.log"; fail "building the example"; }
ctest --test-dir "$ext" --output-on-failure || fail "the example's tests"
"$ext/ur5_controller"
"$ext/ur5_controller_no_allocation"
"$ext/ur5_workspace_map"

echo "== regeneration"
rebuild() { cmake --build "$ext" >"$work/rebuild.log" 2>&1 || { cat "$work/rebuild.log"; fail "rebuilding"; }; }
rebuild
grep -q "no work to do" "$work/rebuild.log" || { cat "$work/rebuild.log"; fail "a build with nothing changed did work"; }
for changed in "$work/ur5.yaml" "$prefix/bin/kingen"; do
  sleep 1 && touch "$changed"  # a coarse file system time stamp must move
  rebuild
  grep -q "kingen: generating ur5.hpp" "$work/rebuild.log" || { cat "$work/rebuild.log"; fail "touching $changed did not regenerate"; }
  # The header came out the same: nothing is recompiled.
  ! grep -q "Building CXX" "$work/rebuild.log" || { cat "$work/rebuild.log"; fail "an unchanged header recompiled"; }
  echo "touching ${changed#"$work"/} regenerates ur5.hpp (unchanged, so nothing recompiles)"
done

echo "== tests/package/rename: renaming a header removes the old one"
src=$work/rename-src  # a copy, so that the step can edit the call and the spec
cp -r tests/package/rename "$src"
cp specs/two_link_arm.yaml "$src/arm.yaml"
ren=$work/rename
cmake -S "$src" -B "$ren" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >"$work/rename.log" ||
  { cat "$work/rename.log"; fail "configuring tests/package/rename"; }
build_rename() { cmake --build "$ren" --target "$1" >"$work/rename.log" 2>&1; }
build_rename uses_arm || { cat "$work/rename.log"; fail "building uses_arm"; }
[ "$("$ren/uses_arm")" = "0.8 0.8" ] || fail "uses_arm printed $("$ren/uses_arm"), not the spec's l2 0.8 twice"
echo "not kingen's" >"$ren/arm/notes.txt"  # a file no target wrote, in their shared include directory
sed -i 's/NAME arm)/NAME arm2)/' "$src/CMakeLists.txt"
sed -i 's/l2: 0.8 /l2: 0.9 /' "$src/arm.yaml"
grep -q "NAME arm2)" "$src/CMakeLists.txt" && grep -q "l2: 0.9 " "$src/arm.yaml" || fail "editing the copy of tests/package/rename"
! build_rename uses_arm || fail "uses_arm still compiles against the renamed header's old arm.hpp"
grep -q "arm\.hpp: No such file" "$work/rename.log" || { cat "$work/rename.log"; fail "uses_arm failed, but not for want of arm.hpp"; }
for f in arm2.hpp base.hpp notes.txt; do [ -e "$ren/arm/$f" ] || fail "renaming arm removed $f or did not write it"; done
[ ! -e "$ren/arm/arm.hpp" ] || fail "arm.hpp is still in the include directory"
build_rename uses_arm2 || { cat "$work/rename.log"; fail "building uses_arm2"; }
[ "$("$ren/uses_arm2")" = "0.9 0.9" ] || fail "uses_arm2 printed $("$ren/uses_arm2"), not the new l2 0.9 twice"
echo "renaming arm to arm2 removes arm.hpp and keeps base.hpp; a consumer of arm.hpp no longer compiles"

echo "== tests/package/python: the Python module, installed"
# The interpreter kingen's own build used (FindPython3's record; it may not be the first python3 on PATH), else python3.
python=$(sed -n 's/^_\{0,1\}Python3_EXECUTABLE:[^=]*=//p' "$build/CMakeCache.txt" | head -n 1)
python=${python:-python3}
pyb=$work/python
cmake -S tests/package/python -B "$pyb" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DUR5_SPEC="$root/specs/ur5.yaml" \
      -DPython3_EXECUTABLE="$(command -v "$python")" >"$work/python.log" ||
  { cat "$work/python.log"; fail "configuring tests/package/python"; }
cmake --build "$pyb" >"$work/python.log" || { cat "$work/python.log"; fail "building the Python module"; }
cmake --install "$pyb" --prefix "$work/python-prefix" >"$work/python.log"
site=$("$python" -c 'import sys; print("lib/python%d.%d/site-packages" % sys.version_info[:2])')
site=$work/python-prefix/$site
[ -f "$site/ur5.pyi" ] || fail "the install lacks $site/ur5.pyi"
PYTHONPATH=$site "$python" -c "
import numpy, ur5
assert ur5.__file__.startswith('$site/ur5.'), ur5.__file__
H, J = ur5.pose_and_jacobian_tool0(numpy.zeros((3, 6)))
assert H.shape == (3, 4, 4) and J.shape == (3, 6, 6)
print('import ur5 from', ur5.__file__.replace('$work/', ''), '- tool0 at q = 0:', H[0, :3, 3])
" || fail "importing the installed module"

echo "== examples/subproject: kingen through add_subdirectory (configure and build plan)"
sub=$work/subproject
cmake -S examples/subproject -B "$sub" -G Ninja >"$work/sub.log" || { cat "$work/sub.log"; fail "configuring the subproject"; }
ninja -C "$sub" -t commands ur5_controller >"$work/sub-plan.log"
for step in "-o kingen/generator/kingen " "kingen/generator/kingen generate $root/specs/ur5.yaml" \
            "-DKINGEN_GENERATED_FORMAT=[0-9]* .*ur5_controller.cpp" "libkingen_runtime.a" "-o ur5_controller "; do
  grep -q -- "$step" "$work/sub-plan.log" || { cat "$work/sub-plan.log"; fail "the subproject's plan lacks '$step'"; }
done
echo "the subproject builds kingen, generates ur5.hpp, builds the runtime and links the controller"
echo "test_package: OK"
