#!/usr/bin/env bash
# Soak: the sorting demo for MINUTES (default 30), a freshly generated table each round, with every container's
# memory, threads and descriptors, the reliable losses and the cycle time tracked; prints the drift and the verdict
# against the targets (memory growth < 5 %, no thread or descriptor growth, no reliable loss).
#   bench/soak/run.sh [MINUTES] [soak_run options...]     from the workspace root, after ./run build
# Uses the demo's classifier (demo_output/, made by ./run demo, or here the same way: a few minutes, once).
# Writes soak_output/: usage.csv, cycles.csv, soak.png, launch.log, soak.mcap (without the camera's frames).
set -euo pipefail
cd "$(dirname "$0")/../.."
minutes=${1:-30}
[ $# -gt 0 ] && shift
set +u
# shellcheck disable=SC1091
source install/setup.bash
set -u
export GPIPM_DATA=${GPIPM_DATA:-$(pwd)/../shared/data}
out=demo_output
if [ ! -f "$out/objects.gpm" ] || [ ! -f "$out/codebook.txt" ]; then
  mkdir -p "$out"
  echo "soak: the demo's training data (turntable views of every category, a few minutes, once)"
  gpipm sim dataset -o "$out/descriptors.csv" --instances 3 --azimuths 6 --save-codebook "$out/codebook.txt"
  gpipm learn train "$out/descriptors.csv" -o "$out/objects.gpm"
fi
bin=install/gpipm_benchmarks/lib/gpipm_benchmarks/soak_run
[ -x "$bin" ] || { echo "soak_run not built ($bin): ./run build" >&2; exit 2; }
exec "$bin" --minutes "$minutes" --model "$out/objects.gpm" --codebook "$out/codebook.txt" --out soak_output "$@"
