#!/usr/bin/env bash
# The test command: install, build, run every CTest label (crosscheck, cli, ...). Exit non-zero
# on any failure. Benchmarks are built but not run here (they are not tests).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
ctest --test-dir build --output-on-failure --parallel 2 --timeout 600
