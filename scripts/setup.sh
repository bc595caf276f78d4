#!/usr/bin/env bash
# Installs everything a fresh Debian 12 machine lacks to build, test and run ULC.
# Safe to run twice: apt-get and pip skip what is already there, and the script
# skips `apt-get update` when every package is already installed.
set -euo pipefail

APT_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libgtest-dev libgmock-dev        # unit tests
  libbenchmark-dev                 # benchmarks
  libeigen3-dev                    # vehicle model
  libyaml-cpp-dev                  # parameter files
  libcli11-dev                     # command lines
  nlohmann-json3-dev               # ulc_node --summary JSON
  liblcm-dev liblcm-bin libglib2.0-dev   # telemetry (LCM's pkg-config needs glib)
  iproute2 util-linux              # ip + unshare for the private-network LCM test
  can-utils                        # candump, canplayer, log2asc (docs/deployment.md, record test)
  liblcm-java                      # lcm.jar: the Java LCM types for lcm-spy (built with a JDK)
  python3-pip python3-venv
  strace time valgrind             # scripts/bench.sh: syscall counts, max RSS, instructions per frame
  rt-tests                         # cyclictest: scripts/bench.sh measures the platform's wake-up floor
  pybind11-dev python3-dev         # the ulc Python package (python/)
  clang libclang-rt-14-dev         # libFuzzer harnesses (fuzz preset, scripts/fuzz.sh)
  gcovr                            # coverage report and floors (scripts/coverage.sh)
  clang-tidy-22 cppcheck           # static analysis (scripts/static_analysis.sh; clang-tidy-22: docs/reliability.md)
)
PIP_PACKAGES=(cantools matplotlib numpy "dask[distributed]" pytest python-can)   # python-can: the decoding peer of scripts/bench.sh

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: Debian packages already installed"
fi

# Python test tools go into the project's own venv, so the system Python stays untouched.
VENV="${ULC_VENV:-$(cd "$(dirname "$0")/.." && pwd)/.venv}"
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
fi
if ! "$VENV/bin/python" -c "import cantools, matplotlib, numpy, dask.distributed, pytest, can" 2>/dev/null; then
  "$VENV/bin/pip" install -q "${PIP_PACKAGES[@]}"
fi
echo "setup: done (python tools in $VENV)"
