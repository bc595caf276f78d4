#!/usr/bin/env bash
# Behaviour golden: proves a refactor changed no bit of the controller's behaviour.
#
# For every scenario in params/scenarios it produces
#   - the ULC's scenario trace and scores: ulc_scenarios --controllers ulc --trace-dir D --json F NAME
#   - the node's frame log:                 ulc_node --sim --fast --scenario NAME --record F
# and compares the sha256 of each with tests/data/behaviour_golden.txt.
#
#   scripts/behaviour_golden.sh [BUILD_DIR]            check (ctest: behaviour_golden)
#   scripts/behaviour_golden.sh --update [BUILD_DIR]   rewrite the golden file
#
# When behaviour changes ON PURPOSE (a tuning, a new limit, a fixed bug), the check fails; run
# the --update form with a dev build, look at `git diff tests/data/behaviour_golden.txt` (every
# changed line is a scenario whose behaviour changed: it should be the ones you meant) and commit
# the new file together with the change. BUILD_DIR defaults to build/dev.
set -euo pipefail

update=0
if [[ "${1:-}" == "--update" ]]; then update=1; shift; fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/dev}"
golden="$root/tests/data/behaviour_golden.txt"
node="$build/apps/ulc_node"
runner="$build/apps/ulc_scenarios"
for exe in "$node" "$runner"; do
  [[ -x "$exe" ]] || { echo "behaviour_golden: $exe is missing (build ulc_node and ulc_scenarios)" >&2; exit 2; }
done

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$root"
out="$work/behaviour_golden.txt"
for file in params/scenarios/*.yaml; do
  name="$(basename "$file" .yaml)"
  "$runner" --controllers ulc --quiet --trace-dir "$work/trace" --json "$work/$name.json" "$name" >/dev/null
  "$node" --sim --fast --quiet --no-telemetry --scenario "$name" --record "$work/$name.log" >/dev/null
  (cd "$work" && sha256sum "trace/$name.ulc.csv" "$name.json" "$name.log") >>"$out"
done

if (( update )); then
  cp "$out" "$golden"
  echo "behaviour_golden: wrote $golden ($(wc -l <"$golden") checksums)"
  exit 0
fi
if ! diff -u "$golden" "$out"; then
  echo "behaviour_golden: behaviour changed (lines above: - golden, + now)." >&2
  echo "If the change is intended, run: scripts/behaviour_golden.sh --update && git add $golden" >&2
  exit 1
fi
echo "behaviour_golden: all $(wc -l <"$golden") outputs identical"
