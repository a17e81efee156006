#!/usr/bin/env bash
# The README's first command: install the dependencies, build sievelab (Release, all parts that
# this machine can build), and run the default scene headless, writing CSV, frames and plots.
#   bash scripts/quickstart.sh [OUT_DIR]      (default: out/default)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/default}
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
build/app/sievelab run default --out "$out" --force \
  --frames "$out/frames" --frame-every 0.02 --size 1280x720 --view oblique
echo
echo "sievelab: results in $out (timeseries.csv, cycles.csv, blocking.csv, summary.json, residue.png, blocking.png, frames/)"
