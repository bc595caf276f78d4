#!/usr/bin/env bash
# The installed package as a consumer sees it (issue 11). Installs the built tree BUILD into a
# temporary prefix, then checks:
#   - ulcConfig.cmake, its version file and the pkg-config files; the LCM types (C++ headers,
#     Python package, Java jar when built); the systemd unit pointing at the installed program;
#   - every installed program's --version; ulc_node and ulc_scenarios run from / and find
#     their parameters in the install; ULC_DATA_DIR overrides that;
#   - examples/ built against the install with find_package(ulc), each run;
#   - when the build has the Python package: python/examples/python_sweep.py run from / against
#     the installed package (share/ulc/python), which finds the installed parameters;
#   - examples/subproject: ULC through FetchContent/add_subdirectory with apps, simulator and
#     LCM off and every package but yaml-cpp hidden, building and running link_controller.
# Usage: scripts/test_install.sh BUILD_DIR [SOURCE_DIR]   (ctest runs it as install.consumers)
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "${2:-$(dirname "$0")/..}" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
step() { echo "== $*"; }
prefix="$tmp/prefix"
version="$(sed -n 's/^#define ULC_VERSION "\(.*\)"/\1/p' "$build/include/ulc/version.hpp")"
[ -n "$version" ] || fail "no ULC_VERSION in $build/include/ulc/version.hpp"

step "install $build into $prefix (ULC $version)"
cmake --install "$build" --prefix "$prefix" >/dev/null
for f in lib/cmake/ulc/ulcConfig.cmake lib/cmake/ulc/ulcConfigVersion.cmake \
         lib/cmake/ulc/ulcTargets.cmake include/ulc/version.hpp include/ulc/core/controller.hpp \
         include/ulc/client/client.hpp include/can_io/candump.hpp include/ulc_lcm/telemetry_t.hpp \
         share/ulc/params/pacifica.yaml share/ulc/params/controller.yaml \
         share/ulc/params/scenarios/demo_drive.yaml share/ulc/dbc/pacifica_dbw.dbc \
         share/ulc/lcm/ulc_telemetry.lcm share/ulc/lcm/ulc_command.lcm \
         share/ulc/python/ulc_lcm/__init__.py lib/systemd/system/ulc_node@.service \
         share/doc/ulc/LICENSE share/doc/ulc/docs/deployment.md bin/ulc_node bin/ulc_decode \
         bin/ulc_scenarios; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
if grep -q 'ULC_LCM_JAVA:INTERNAL=ON' "$build/CMakeCache.txt"; then
  [ -e "$prefix/share/java/ulc_lcm_types.jar" ] || fail "not installed: share/java/ulc_lcm_types.jar"
  jar tf "$prefix/share/java/ulc_lcm_types.jar" | grep -q 'ulc_lcm/telemetry_t.class' ||
    fail "the jar lacks ulc_lcm/telemetry_t.class"
fi
grep -q "^ExecStart=.*$prefix/bin/ulc_node --can %I" "$prefix/lib/systemd/system/ulc_node@.service" ||
  fail "the unit does not start $prefix/bin/ulc_node"
if command -v systemd-analyze >/dev/null; then
  mkdir -p "$tmp/unit"
  cp "$prefix/lib/systemd/system/ulc_node@.service" "$tmp/unit/ulc_node@can0.service"
  systemd-analyze verify "$tmp/unit/ulc_node@can0.service" || fail "systemd-analyze verify: the unit"
fi
PYTHONPATH="$prefix/share/ulc/python" python3 -c \
  'import ulc_lcm; m = ulc_lcm.telemetry_t(); m.ulc_version = "x"; ulc_lcm.telemetry_t.decode(m.encode())' ||
  fail "the installed Python LCM types do not round-trip"

step "pkg-config"
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
for pc in ulc-common ulc-dbw ulc-params ulc-core ulc-bridge ulc-client ulc-sim ulc-can_io; do
  [ "$(pkg-config --modversion "$pc")" = "$version" ] || fail "pkg-config $pc version"
done
pkg-config --libs ulc-core | grep -q -- "-lulc_core .*-lulc_dbw" || fail "pkg-config --libs ulc-core: $(pkg-config --libs ulc-core)"
# shellcheck disable=SC2046  # the flags are words
c++ -std=c++17 -o "$tmp/decode_log_pc" "$src/examples/decode_log.cpp" \
  $(pkg-config --cflags --libs ulc-dbw ulc-can_io) || fail "building decode_log with pkg-config"

step "installed programs, run from /"
for p in ulc_node ulc_decode ulc_scenarios; do
  out="$("$prefix/bin/$p" --version)" || fail "$p --version exit $?"
  [ "$(echo "$out" | head -n 1)" = "$p $version" ] || fail "$p --version says: $out"
done
(cd / && "$prefix/bin/ulc_node" --sim --fast --duration 2 --no-telemetry --quiet \
   --record "$tmp/drive.log" --summary "$tmp/summary.json") || fail "installed ulc_node --sim"
grep -q "\"version\": *\"$version\"" "$tmp/summary.json" || fail "the summary lacks the version"
(cd / && "$prefix/bin/ulc_scenarios" --list >"$tmp/list.txt") || fail "installed ulc_scenarios --list"
grep -q '^demo_drive ' "$tmp/list.txt" || fail "ulc_scenarios --list lacks demo_drive"
if (cd / && ULC_DATA_DIR="$tmp/nowhere" "$prefix/bin/ulc_scenarios" --list >"$tmp/err.txt" 2>&1); then
  fail "ulc_scenarios ignored ULC_DATA_DIR"
fi
grep -q "$tmp/nowhere/params" "$tmp/err.txt" || fail "the ULC_DATA_DIR error does not name it: $(cat "$tmp/err.txt")"

step "examples/ against the install (find_package(ulc))"
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S "$src/examples" -B "$tmp/examples" "${gen[@]}" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$tmp/examples" >"$tmp/examples.log" 2>&1 || { tail -40 "$tmp/examples.log"; fail "examples build"; }
"$tmp/examples/decode_log" "$tmp/drive.log" >"$tmp/decoded.txt" || fail "decode_log exit $?"
"$tmp/decode_log_pc" "$tmp/drive.log" | cmp -s - "$tmp/decoded.txt" || fail "decode_log (pkg-config) differs"
grep -q ' UlcReport SPEED_REF=' "$tmp/decoded.txt" || fail "decode_log printed no 0x078"
"$tmp/examples/link_controller" || fail "link_controller exit $?"
"$tmp/examples/own_transport" || fail "own_transport exit $?"
"$tmp/examples/drive_with_client" || fail "drive_with_client exit $?"

python="$(cat "$build/python/interpreter.txt" 2>/dev/null || true)"
if [ -f "$build/python/ulc/__init__.py" ] && [ -n "$python" ]; then
  step "the Python sweep example against the installed package"
  pkg="$prefix/share/ulc/python"
  [ -e "$pkg/ulc/__init__.py" ] || fail "not installed: share/ulc/python/ulc"
  [ -e "$prefix/share/doc/ulc/examples/python_sweep.py" ] || fail "not installed: the Python sweep example"
  # PYTHONPATH comes before the venv's site-packages (and its ulc-build.pth): the installed
  # package is the one imported, which the check below proves; no ULC_PARAMS_DIR.
  where="$(cd / && env -u ULC_PARAMS_DIR PYTHONPATH="$pkg" "$python" -c \
    'import ulc; print(ulc.__file__); print(ulc.default_params_dir())')" || fail "import the installed ulc"
  [ "$(echo "$where" | sed -n 1p)" = "$pkg/ulc/__init__.py" ] || fail "imported ulc from: $where"
  [ "$(echo "$where" | sed -n 2p)" = "$prefix/share/ulc/params" ] ||
    fail "the installed ulc takes its parameters from: $(echo "$where" | sed -n 2p)"
  (cd / && env -u ULC_PARAMS_DIR PYTHONPATH="$pkg" "$python" \
     "$prefix/share/doc/ulc/examples/python_sweep.py" --masses 2000 2600 --scenario speed_steps \
     --duration 20 --out "$tmp/python_sweep.png" >"$tmp/sweep.log" 2>&1) ||
    { tail -20 "$tmp/sweep.log"; fail "python_sweep.py against the install"; }
  [ -s "$tmp/python_sweep.png" ] || fail "python_sweep.py wrote no plot"
fi

step "examples/subproject: FetchContent of the source tree, yaml-cpp as the only dependency"
hidden=()
for pkg in Eigen3 CLI11 PkgConfig nlohmann_json GTest benchmark Java; do
  hidden+=("-DCMAKE_DISABLE_FIND_PACKAGE_$pkg=ON")
done
cmake -S "$src/examples/subproject" -B "$tmp/subproject" "${gen[@]}" -DULC_SOURCE_DIR="$src" \
  --no-warn-unused-cli "${hidden[@]}" >"$tmp/subproject.log" || { cat "$tmp/subproject.log"; fail "configure"; }
cmake --build "$tmp/subproject" --target link_controller >"$tmp/subproject-build.log" 2>&1 ||
  { tail -40 "$tmp/subproject-build.log"; fail "subproject build"; }
"$tmp/subproject/link_controller" || fail "subproject link_controller exit $?"
echo "install ok: ULC $version"
