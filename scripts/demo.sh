#!/usr/bin/env bash
# The main job: installs what is missing, builds, and decodes the sample drive log.
# (Becomes the simulator demo once ulc_node lands.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target ulc_decode
./build/release/apps/ulc_decode tests/data/sample_drive.log
