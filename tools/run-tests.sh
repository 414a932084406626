#!/usr/bin/env bash
# The test command of the README quick start: install what is missing, build, run the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
# Every test, the CI soak included (label `soak`; RUN_SERIAL keeps it alone on the machine).
ctest --test-dir build --output-on-failure -j "$(nproc)"
