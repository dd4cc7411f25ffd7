#!/usr/bin/env bash
# Sustained recording: 3 publishers of 640x480 xyz+rgb clouds (4.9 MB each) at 30 Hz for SECONDS, recorded by
# `gpipm bag record` with zstd and without compression. Prints, per mode, what was published and recorded
# (drops), the incoming data rate the recorder kept up with, the file size ratio, and then a plain sequential
# write of the same number of bytes to the same disk with dd, beside the MCAP writer's own throughput.
#   source install/setup.bash; bench/bag/record_bench.sh [SECONDS] [DIR]
set -euo pipefail
seconds=${1:-10}
dir=${2:-/tmp/gpipm_record_bench}
mkdir -p "$dir"
export GPIPM_DOMAIN_ID=${GPIPM_DOMAIN_ID:-231}
publisher=""
IFS=: read -ra prefixes <<< "${COLCON_PREFIX_PATH:-}"
for p in "${prefixes[@]}"; do
  [[ -x "$p/gpipm_bag/lib/gpipm_bag/bag_test_publisher" ]] && publisher="$p/gpipm_bag/lib/gpipm_bag/bag_test_publisher"
  [[ -x "$p/lib/gpipm_bag/bag_test_publisher" ]] && publisher="$p/lib/gpipm_bag/bag_test_publisher"
done
[[ -n "$publisher" ]] || { echo "bag_test_publisher not found: source install/setup.bash first" >&2; exit 1; }
count=$((seconds * 30))
cloud_bytes=$((640 * 480 * 16))

run_mode() {
  local mode=$1 out="$dir/record_$1.mcap"
  rm -f "$out"
  gpipm bag record -o "$out" --compression "$mode" --regex '^/cam[0-9]/points$' --no-progress \
    > "$dir/record_$mode.log" 2>&1 &
  local rec=$!
  sleep 1
  local pids=()
  for i in 0 1 2; do
    "$publisher" --topic "/cam$i/points" --kind cloud --rate 30 --count "$count" --linger 10 \
      > "$dir/pub_${mode}_$i.log" 2>&1 &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p"; done
  kill -INT "$rec"
  wait "$rec"
  local published=0 pub_seconds=0
  for i in 0 1 2; do
    read -r n s < <(sed -n 's/^published \([0-9]*\) in \([0-9.]*\) s$/\1 \2/p' "$dir/pub_${mode}_$i.log")
    published=$((published + n))
    pub_seconds=$(awk -v a="$pub_seconds" -v b="$s" 'BEGIN { print (b > a) ? b : a }')
  done
  local recorded dropped size
  recorded=$(gpipm bag info "$out" --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["messages"])')
  dropped=$(sed -n 's/.*\/cam[0-9]\/points.* \([0-9]*\)$/\1/p' "$dir/record_$mode.log" | awk '{ s += $1 } END { print s + 0 }')
  size=$(stat -c %s "$out")
  awk -v m="$mode" -v p="$published" -v r="$recorded" -v d="$dropped" -v t="$pub_seconds" -v b="$cloud_bytes" -v s="$size" \
    'BEGIN { printf "%-5s  published %5d  recorded %5d  missing %d  DDS-dropped %d  publish rate %.1f Hz/topic  incoming %.0f MB/s  file %.2f of the data\n",
             m, p, r, p - r, d, p / 3 / t, p * b / t / 1e6, s / (r * b) }'
}

echo "# 3 x 640x480 clouds at 30 Hz for ${seconds} s ($((cloud_bytes * 90 / 1000000)) MB/s offered), recorded by gpipm bag record"
run_mode zstd
run_mode none
bytes=$(stat -c %s "$dir/record_none.mcap")
echo "# plain sequential write of the same $((bytes / 1000000)) MB to the same disk (dd, fdatasync):"
dd if=/dev/zero of="$dir/dd.bin" bs=4M count=$((bytes / 4194304 + 1)) conv=fdatasync 2>&1 | tail -1
rm -f "$dir/dd.bin"
echo "# the MCAP writer alone on the same data size (mcap_write_bench):"
bench_exe=""
for p in "${prefixes[@]}"; do
  [[ -x "$p/gpipm_benchmarks/lib/gpipm_benchmarks/mcap_write_bench" ]] && bench_exe="$p/gpipm_benchmarks/lib/gpipm_benchmarks/mcap_write_bench"
  [[ -x "$p/lib/gpipm_benchmarks/mcap_write_bench" ]] && bench_exe="$p/lib/gpipm_benchmarks/mcap_write_bench"
done
if [[ -n "$bench_exe" ]]; then "$bench_exe"; else echo "(mcap_write_bench not built)"; fi
