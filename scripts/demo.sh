#!/usr/bin/env bash
# The main job: installs what is missing, builds what is missing (release preset), and drives
# the virtual Pacifica through the demo scenario (params/scenarios/demo_drive.yaml: start from
# park, 15 m/s, a lane change, a 120 m curve, a stop) with ulc_node --sim --fast, showing the
# progress line and the summary. Extra arguments go to ulc_node (e.g. --scenario s_curve);
# --real-time runs the drive at the speed of the clock instead of as fast as the CPU allows.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target ulc_node

out=build/release/demo
mkdir -p "$out"
speed=(--fast)
scenario=(--scenario demo_drive)
name=demo_drive
args=()
prev=""
for a in "$@"; do
  case "$a" in
    --real-time) speed=() ;;
    --scenario) scenario=(); args+=("$a") ;;
    *) args+=("$a"); [ "$prev" = --scenario ] && name="$(basename "$a" .yaml)" ;;
  esac
  prev="$a"
done
./build/release/apps/ulc_node --sim "${speed[@]}" "${scenario[@]}" \
  --record "$out/$name.log" --summary "$out/$name.json" "${args[@]}"
echo "demo: every frame in $out/$name.log (candump -L), the summary in $out/$name.json"
