#!/usr/bin/env bash
# Segmentation in clutter: gpipm's TableSegmenter (the params file as given: image-space surface edges) beside PCL's
# LCCP anchor and the thesis's Euclidean chain, scored against the mOSD ground truth in one process
# (clutter_bench.cpp); then ours with edges.enabled false (clusters split by LCCP). Prints every scene, the totals
# and the time ratio to LCCP.
#
#   GPIPM_DATA               shared data folder (default: ../shared/data beside the workspace)
#   GPIPM_PERCEPTION_PARAMS  params file (default: the workspace's config/perception.params.yaml)
#   GPIPM_BENCH_OUT          directory for the clusters variant's params and the PNGs (default: a new one under /tmp)
#   GPIPM_BENCH_PNG=1        also write each scene's segmentation against its ground truth
# Needs the workspace sourced (install/setup.bash). Extra arguments replace the scene folder (PCDs or folders).
set -eu
script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ws=$(cd "$script_dir/../../../.." && pwd)
[[ -f "$ws/config/perception.params.yaml" ]] || ws=$(cd "$script_dir/../.." && pwd)
data=${GPIPM_DATA:-$ws/../shared/data}
params=${GPIPM_PERCEPTION_PARAMS:-$ws/config/perception.params.yaml}
out=${GPIPM_BENCH_OUT:-$(mktemp -d /tmp/gpipm_clutter_bench.XXXXXX)}
bench=$script_dir/clutter_bench
[[ -x "$bench" ]] || bench=$(dirname "$(command -v gpipm)")/../../gpipm_benchmarks/lib/gpipm_benchmarks/clutter_bench
scenes=("$@")
[[ ${#scenes[@]} -gt 0 ]] || scenes=("$data/scenes/mosd")
for s in "${scenes[@]}" "$params"; do [[ -e "$s" ]] || { echo "clutter_run.sh: $s not found (set GPIPM_DATA)" >&2; exit 2; }; done
mkdir -p "$out"
sed 's/^\(      enabled:\) true/\1 false/' "$params" > "$out/clusters.params.yaml"
png() { [[ "${GPIPM_BENCH_PNG:-0}" = 1 ]] && echo "--png $out/$1" || true; }
echo "== $params (load $(cut -d' ' -f1-3 /proc/loadavg))"
"$bench" --params "$params" --methods gpipm,lccp,thesis $(png default) "${scenes[@]}"
echo
echo "== the same with edges.enabled: false (Euclidean clusters split by LCCP)"
"$bench" --params "$out/clusters.params.yaml" --methods gpipm,lccp $(png clusters) "${scenes[@]}"
echo "outputs in $out"
