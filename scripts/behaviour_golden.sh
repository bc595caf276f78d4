#!/usr/bin/env bash
# Behaviour golden: proves a refactor changed no bit of the controller's behaviour.
#
# For every scenario in params/scenarios it takes
#   - the ULC's scenario trace and scores: one `ulc_scenarios --trace-dir D --json F` run over
#     every scenario, split per scenario into D/NAME.ulc.csv and NAME.json (the ULC's run alone,
#     the bytes `ulc_scenarios --controllers ulc --json NAME.json NAME` writes)
#   - the node's frame log:                 ulc_node --sim --fast --scenario NAME --record F
# and compares the sha256 of each with tests/data/behaviour_golden.txt.
#
#   scripts/behaviour_golden.sh [BUILD_DIR]                 check
#   scripts/behaviour_golden.sh --suite DIR [BUILD_DIR]     check, with the scenario run of the
#       test scenario_suite_goal (its DIR/trace/ and DIR/results.json; ctest: behaviour_golden,
#       so that the suite runs once for both tests)
#   scripts/behaviour_golden.sh --update [BUILD_DIR]        rewrite the golden file
#
# When behaviour changes ON PURPOSE (a tuning, a new limit, a fixed bug), the check fails; run
# the --update form with a dev build, look at `git diff tests/data/behaviour_golden.txt` (every
# changed line is a scenario whose behaviour changed: it should be the ones you meant) and commit
# the new file together with the change. BUILD_DIR defaults to build/dev.
set -euo pipefail

update=0
suite=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --update) update=1; shift ;;
    --suite) suite="$2"; shift 2 ;;
    *) break ;;
  esac
done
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
if [[ -z "$suite" ]]; then
  suite="$work/suite"; mkdir -p "$suite"
  "$runner" --controllers ulc --quiet --trace-dir "$suite/trace" --json "$suite/results.json" >/dev/null
fi
[[ -f "$suite/results.json" ]] || { echo "behaviour_golden: $suite/results.json is missing" >&2; exit 2; }
# Each scenario's ULC run alone, as ulc_scenarios writes it (nlohmann::json's dump(2): sorted
# keys, two-space indent, shortest round-trip numbers, a final newline).
python3 - "$suite/results.json" "$work" <<'PY'
import json, sys
results = json.load(open(sys.argv[1]))
for run in results["runs"]:
    if run["controller"] == "ulc":
        with open("%s/%s.json" % (sys.argv[2], run["scenario"]), "w") as f:
            f.write(json.dumps({"goal": [], "runs": [run]}, indent=2, ensure_ascii=False) + "\n")
PY
mkdir -p "$work/trace"
out="$work/behaviour_golden.txt"
for file in params/scenarios/*.yaml; do
  name="$(basename "$file" .yaml)"
  for f in "$suite/trace/$name.ulc.csv" "$work/$name.json"; do
    [[ -f "$f" ]] || { echo "behaviour_golden: $f is missing (scenario $name not run)" >&2; exit 2; }
  done
  cp "$suite/trace/$name.ulc.csv" "$work/trace/"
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
