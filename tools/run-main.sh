#!/usr/bin/env bash
# The main job of the README quick start: install what is missing, build, and run the
# paper's scenario (Section VI, Table I) with every component its own DDS process.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
exec build/bin/tether run deployment/paper.yaml "$@"
