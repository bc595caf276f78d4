#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test with ctest.
# Usage: scripts/test.sh [preset]   (preset: dev (default), release or coverage (Debug with gcov,
#        ASan and UBSan); see CMakePresets.json; scripts/coverage.sh adds the coverage report
#        and floors)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-dev}"
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH"   # cantools for the cross-check tests
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# The venv imports the ulc Python package from this build (python/CMakeLists.txt; the
# sanitizer build has none).
if [ -d "build/$preset/python/ulc" ]; then
  site="$("${ULC_VENV:-$PWD/.venv}/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
  echo "$PWD/build/$preset/python" > "$site/ulc-build.pth"
fi
if [ "$preset" = coverage ]; then   # figures of this run only (scripts/coverage.sh reports them)
  find build/coverage -name '*.gcda' -delete
fi
ctest --preset "$preset"
