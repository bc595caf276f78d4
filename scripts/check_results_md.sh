#!/usr/bin/env bash
# Checks that docs/results.md's command reproduces its tables exactly, without touching it:
# runs the command's ulc_scenarios part (docs/results.md, "Produced by") with --results-md on a
# copy of the file and diffs the copy against the original.
#
#   scripts/check_results_md.sh [ULC_SCENARIOS]     (default build/dev/apps/ulc_scenarios)
# ctest: results_md_reproduces. Exit 0 identical, 1 the tables differ (regenerate docs/results.md
# with the documented command and commit it), 2 cannot run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runner="${1:-$root/build/dev/apps/ulc_scenarios}"
[[ -x "$runner" ]] || { echo "check_results_md: $runner is missing (build ulc_scenarios)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$root/docs/results.md" "$work/results.md"
cd "$root"
"$runner" --quiet --json "$work/scenario_results.json" --results-md "$work/results.md" \
  --goal-exceptions params/goal_exceptions.yaml > "$work/out.txt" || { cat "$work/out.txt" >&2; exit 2; }
if ! diff -u "$root/docs/results.md" "$work/results.md"; then
  echo "check_results_md: docs/results.md is not what its command writes; regenerate it" >&2
  exit 1
fi
echo "docs/results.md reproduces"
