#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install, build, and evaluate the model at the
# thesis's Table I spin (both forms). A later stage replaces this with the validation report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
echo "== f15check eval at the Table I spin (examples/table1_spin.json)"
./build/cli/f15check eval < examples/table1_spin.json
sed 's/"fast"/"reference"/' examples/table1_spin.json | ./build/cli/f15check eval
