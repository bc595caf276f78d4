#!/usr/bin/env bash
# Static analysis of the project's own sources (ulc/, can_io/, apps/; not the tests, benchmarks
# or fuzz harnesses): clang-tidy with the repository's .clang-tidy (warnings are errors) and
# cppcheck; both must be clean. A suppression sits on the line it concerns, with its reason
# (`// NOLINT(check): why` or `// cppcheck-suppress id ; why`).
# Usage: scripts/static_analysis.sh [BUILD_DIR]   (a configured build with compile_commands.json;
#        default build/dev, configured here if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null   # clang, libFuzzer, clang-tidy, cppcheck
build="${1:-build/dev}"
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

start=$(date +%s)
status=0
# -j2: the machine has two cores. Headers are checked through the units that include them.
run-clang-tidy -p "$build" -j 2 -quiet "${files[@]}" >"$build/clang-tidy.log" 2>&1 || status=$?
sed 's/\x1b\[[0-9;]*m//g' "$build/clang-tidy.log" | grep -E "(warning|error): " | sort -u || true
echo "clang-tidy: exit $status, $(( $(date +%s) - start )) s"
[ "$status" -eq 0 ] || { echo "clang-tidy: findings above (full log: $build/clang-tidy.log)"; exit 1; }

start=$(date +%s)
cppcheck --project="$build/compile_commands.own.json" --enable=warning,performance,portability --inline-suppr --error-exitcode=1 \
  --std=c++17 --quiet -j 2 --suppress=missingIncludeSystem
echo "cppcheck: clean, $(( $(date +%s) - start )) s"
