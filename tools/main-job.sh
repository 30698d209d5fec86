#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install, build, and write the validation report
# (every thesis run, every time history, the golden scorecard) to report/index.html.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
./build/cli/f15check report --out report
echo "The validation report: $(pwd)/report/index.html"
