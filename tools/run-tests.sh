#!/usr/bin/env bash
# The test command of the README quick start: install what is missing, build, run the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
# Every test but the CI soak (label `soak`): it finds a robustness defect that is not fixed
# yet, the loop diverging after a run of faults in about one soak in three (README, Soak
# tests). Run it with: ctest --test-dir build -L soak --output-on-failure
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE soak
