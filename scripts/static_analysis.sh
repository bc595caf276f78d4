#!/usr/bin/env bash
# Static analysis of the project's own sources (ulc/, can_io/, apps/; not the tests, benchmarks
# or fuzz harnesses): clang-tidy with the repository's .clang-tidy (warnings are errors) and
# cppcheck; both must be clean. A suppression sits on the line it concerns, with its reason
# (`// NOLINT(check): why` or `// cppcheck-suppress id ; why`).
# clang-tidy is Debian's clang-tidy-22 (CLANG_TIDY=... for another): since LLVM 21 it does not
# run its checks' matchers over the system headers (Eigen, CLI11, yaml-cpp, the standard
# library), whose findings it never reports; clang-tidy 14 matched all of them and discarded the
# results, about two thirds of a unit's time (docs/reliability.md, "CI and its budget").
# Usage: scripts/static_analysis.sh [BUILD_DIR]   (a configured build with compile_commands.json;
#        default build/dev, configured here if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null   # clang, libFuzzer, clang-tidy-22, cppcheck
build="${1:-build/dev}"
clang_tidy="${CLANG_TIDY:-clang-tidy-22}"
if [ ! -f "$build/compile_commands.json" ]; then
  cmake --preset "$(basename "$build")" >/dev/null
fi
# The LCM headers are generated at build time: make them exist before the tools read includes.
cmake --build "$build" --target ulc_lcm_gen >/dev/null 2>&1 || true

src="$PWD"
files=()
while IFS= read -r f; do files+=("$f"); done < <(
  python3 - "$build/compile_commands.json" "$src" <<'PY'
import json, os, sys
db, src = sys.argv[1], sys.argv[2]
seen, own = set(), []
for e in json.load(open(db)):
    f = os.path.normpath(os.path.join(e["directory"], e["file"]))
    rel = os.path.relpath(f, src)
    if rel.split(os.sep)[0] in ("ulc", "can_io", "apps") and f not in seen:
        seen.add(f)
        own.append(e)
        print(f)
# cppcheck reads the same units from a database of its own.
with open(os.path.join(os.path.dirname(db), "compile_commands.own.json"), "w") as out:
    json.dump(own, out, indent=1)
PY
)
echo "static analysis: ${#files[@]} translation units"

# Two units at a time (the machine has two cores); headers are checked through the units that
# include them. Each unit's findings and CPU time go to $build/clang-tidy/: on a shared machine
# the CPU seconds, not the wall time, are the figure to compare (docs/reliability.md).
start=$(date +%s)
tidy="$build/clang-tidy"
rm -rf "$tidy" && mkdir -p "$tidy"
printf '%s\n' "${files[@]}" | CLANG_TIDY="$clang_tidy" TIDY="$tidy" BUILD="$build" SRC="$src" xargs -P 2 -n 1 bash -c '
  rel="${1#"$SRC"/}"; log="$TIDY/${rel//\//_}"
  if /usr/bin/time -f "%U %S" -o "$log.cpu" "$CLANG_TIDY" -p "$BUILD" --quiet "$1" >"$log.log" 2>&1; then
    touch "$log.clean"
  fi
  echo "$rel" >"$log.name"' _
failed=0
for name in "$tidy"/*.name; do
  log="${name%.name}"
  if [ ! -f "$log.clean" ]; then
    failed=$((failed + 1))
    grep -E "(warning|error): " "$log.log" || tail -5 "$log.log"
  fi
done
cpu="$(cat "$tidy"/*.cpu | awk '{ s += $1 + $2 } END { printf "%.0f", s }')"
echo "$clang_tidy: ${#files[@]} units, $failed with findings, $(( $(date +%s) - start )) s, CPU $cpu s; the slowest (CPU s):"
for name in "$tidy"/*.name; do
  printf '%s %s\n' "$(tail -n 1 "${name%.name}.cpu" | awk '{ printf "%.1f", $1 + $2 }')" "$(cat "$name")"
done | sort -rn | head -5 | sed 's/^/  /'
[ "$failed" -eq 0 ] || { echo "clang-tidy: findings above (each unit's log: $tidy/)"; exit 1; }

start=$(date +%s)
cppcheck --project="$build/compile_commands.own.json" --enable=warning,performance,portability --inline-suppr --error-exitcode=1 \
  --std=c++17 --quiet -j 2 --suppress=missingIncludeSystem
echo "cppcheck: clean, $(( $(date +%s) - start )) s"
