#!/usr/bin/env bash
# Transport benchmark: gpipm intra-process handover, inter-process throughput and latency for 640x480 x/y/z/rgb
# clouds (4 915 200 bytes), beside ddsperf on the same sample size, DDS configuration, domain and history QoS.
#
#   GPIPM_BENCH_BIN_DIR   directory holding transport_bench (default: next to this script, else
#                         <prefix>/lib/gpipm_benchmarks for each prefix of CMAKE_PREFIX_PATH)
#   GPIPM_BENCH_DOMAIN    DDS domain for every process (default 220)
#   CYCLONEDDS_URI        DDS configuration (default: the workspace's config/cyclonedds.xml, else the one installed
#                         with gpipm_runtime); gpipm and ddsperf both read it
#   GPIPM_BENCH_SECONDS   throughput run length per tool and run (default 8)
#   GPIPM_BENCH_REPEAT    throughput runs per tool, alternating (default 3); the median run counts
#   GPIPM_BENCH_DEPTH     "all" (default: reliable keep-all) or N for reliable keep-last N, for gpipm and ddsperf
#   GPIPM_BENCH_MALLOC    1 (default): also run gpipm's cloud transfers with GPIPM_MALLOC_TUNING=0 (glibc's default
#                         malloc thresholds) and ddsperf with the thresholds gpipm sets; 0: skip those runs
#   GPIPM_BENCH_OUT       directory for the raw outputs (default: a new directory under /tmp)
# About 2.7 minutes. Every process this script starts is ended on exit, by pid.
set -u

script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

find_bin_dir() {
  if [[ -n "${GPIPM_BENCH_BIN_DIR:-}" ]]; then
    echo "$GPIPM_BENCH_BIN_DIR"
    return
  fi
  if [[ -x "$script_dir/transport_bench" ]]; then
    echo "$script_dir"
    return
  fi
  local IFS=:
  for prefix in ${CMAKE_PREFIX_PATH:-} ${COLCON_PREFIX_PATH:-}; do
    for d in "$prefix/lib/gpipm_benchmarks" "$prefix/gpipm_benchmarks/lib/gpipm_benchmarks"; do
      [[ -x "$d/transport_bench" ]] && { echo "$d"; return; }
    done
  done
}

bin_dir=$(find_bin_dir)
BENCH="$bin_dir/transport_bench"
if [[ -z "$bin_dir" || ! -x "$BENCH" ]]; then
  echo "run.sh: transport_bench not found; set GPIPM_BENCH_BIN_DIR (e.g. /tmp/build-bench) or source the install" \
       "that contains lib/gpipm_benchmarks" >&2
  exit 2
fi
DDSPERF=$(command -v ddsperf || true)
if [[ -z "$DDSPERF" ]]; then
  echo "run.sh: ddsperf not found (Debian package cyclonedds-tools)" >&2
  exit 2
fi

if [[ -z "${CYCLONEDDS_URI:-}" ]]; then
  cfg=""
  if [[ -r "$script_dir/../../config/cyclonedds.xml" ]]; then
    cfg=$(cd "$script_dir/../../config" && pwd)/cyclonedds.xml
  else
    IFS=: read -r -a prefixes <<< "${CMAKE_PREFIX_PATH:-}"
    for prefix in "${prefixes[@]}"; do
      [[ -r "$prefix/share/gpipm_runtime/cyclonedds.xml" ]] && { cfg="$prefix/share/gpipm_runtime/cyclonedds.xml"; break; }
    done
  fi
  [[ -z "$cfg" ]] && { echo "run.sh: no cyclonedds.xml found; set CYCLONEDDS_URI" >&2; exit 2; }
  export CYCLONEDDS_URI="file://$cfg"
fi
DOMAIN=${GPIPM_BENCH_DOMAIN:-220}
export GPIPM_DOMAIN_ID=$DOMAIN
unset ROS_DOMAIN_ID GLIBC_TUNABLES GPIPM_MALLOC_TUNING
SECS=${GPIPM_BENCH_SECONDS:-8}
REPEAT=${GPIPM_BENCH_REPEAT:-3}
DEPTH=${GPIPM_BENCH_DEPTH:-all}
MALLOC_RUNS=${GPIPM_BENCH_MALLOC:-1}
OUT=${GPIPM_BENCH_OUT:-$(mktemp -d /tmp/gpipm-bench-transport.XXXXXX)}
mkdir -p "$OUT"
SIZE=4915200
# The malloc thresholds gpipm_runtime sets for itself (Context), given to ddsperf so both run with the same heap.
GPIPM_MALLOC="glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=134217728"

if [[ "$DEPTH" == all ]]; then
  QOS_ARGS=(--keep-all); DDSPERF_K=(-k all); QOS_TEXT="reliable keep-all"
else
  QOS_ARGS=(--depth "$DEPTH"); DDSPERF_K=(-k "$DEPTH"); QOS_TEXT="reliable keep-last $DEPTH"
fi

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
}
trap cleanup EXIT
trap 'exit 130' INT TERM
bg() { "$@" & pids+=($!); }

if [[ $(id -u) -eq 0 ]]; then
  sysctl -q -w net.core.rmem_max=33554432 net.core.wmem_max=33554432 || true
fi
load() { echo "# load $(cut -d' ' -f1-3 /proc/loadavg)"; }
echo "# transport benchmark  $(date -Is)  host $(hostname)  $(nproc) cores"
echo "# bench $BENCH"
echo "# ddsperf $DDSPERF, domain $DOMAIN, CYCLONEDDS_URI=$CYCLONEDDS_URI"
echo "# rmem_max $(sysctl -n net.core.rmem_max) wmem_max $(sysctl -n net.core.wmem_max); raw outputs in $OUT"

get() {  # FILE KEY -> the value of "RESULT KEY=value", or nan
  local v
  v=$(grep -h "^RESULT $2=" "$1" 2>/dev/null | tail -n1 | cut -d= -f2)
  echo "${v:-nan}"
}
show() { grep -v '^RESULT ' "$1" | grep -v '^# domain' | sed 's/^/    /'; }

# ---- 1. intra-process ---------------------------------------------------------------------------------------
load
echo "== intra-process handover ($BENCH intra)"
timeout 60 "$BENCH" intra > "$OUT/intra.txt" 2>&1 || echo "    intra FAILED (exit $?)"
show "$OUT/intra.txt"

# ---- 2. inter-process throughput ----------------------------------------------------------------------------
PUB_ARGS=()
gpipm_throughput() {  # NAME [VAR=value...]; the publisher also gets PUB_ARGS
  local name=$1; shift
  bg timeout $((SECS + 50)) env "$@" "$BENCH" sub --seconds "$SECS" "${QOS_ARGS[@]}" > "$OUT/$name-sub.txt" 2>&1
  local sub_pid=$!
  sleep 0.5
  timeout $((SECS + 40)) env "$@" "$BENCH" pub --seconds "$SECS" "${QOS_ARGS[@]}" "${PUB_ARGS[@]}" \
    > "$OUT/$name-pub.txt" 2>&1
  wait "$sub_pid"
  show "$OUT/$name-pub.txt"; show "$OUT/$name-sub.txt"
}
ddsperf_throughput() {  # NAME [VAR=value...] -> sets dds_msgs, dds_mbps, dds_lost
  local name=$1; shift
  bg timeout $((SECS + 30)) env "$@" "$DDSPERF" -i "$DOMAIN" "${DDSPERF_K[@]}" -D $((SECS + 4)) sub \
    > "$OUT/$name-sub.txt" 2>&1
  local dsub=$!
  sleep 0.5
  timeout $((SECS + 30)) env "$@" "$DDSPERF" -i "$DOMAIN" "${DDSPERF_K[@]}" -D "$SECS" pub size "$SIZE" \
    > "$OUT/$name-pub.txt" 2>&1
  sleep 1.5; kill "$dsub" 2>/dev/null; wait "$dsub" 2>/dev/null
  grep ' size ' "$OUT/$name-sub.txt" | sed 's/^/    /'
  # Steady window: from the end of the first 1-s report to the last full report before the publisher left.
  read -r dds_msgs dds_lost <<< "$(awk '
    / participant .*: gone/ { gone = 1 }
    / size [0-9]+ total / && !gone {
      l = ""
      for (i = 1; i <= NF; i++) { if ($i == "total") tot = $(i + 1); if ($i == "lost" && l == "") l = $(i + 1) }
      n++; t[n] = $2; c[n] = tot; lost = l }
    END { if (n < 4) { print "nan nan"; exit }
          printf "%.1f %d\n", (c[n-1] - c[1]) / (t[n-1] - t[1]), lost }' "$OUT/$name-sub.txt")"
  dds_mbps=$(awk -v m="$dds_msgs" -v s="$SIZE" 'BEGIN { if (m == "nan") print "nan"; else printf "%.1f", m * s / 1e6 }')
  echo "    ddsperf steady: $dds_msgs msg/s = $dds_mbps MB/s, lost $dds_lost (cumulative)"
}

median() { tr ' ' '\n' | grep -v '^$' | grep -v nan | sort -g | awk '{ a[++n] = $1 } END { if (n == 0) print "nan"; else print a[int((n + 1) / 2)] }'; }

# gpipm and ddsperf alternate, REPEAT times each: their rates swing between runs on this machine (see README.md),
# so each side's figure is its median run and the ratio compares those.
gp_runs=""; dd_runs=""; dd_runs_msgs=""; dd_lost_all=""
for r in $(seq 1 "$REPEAT"); do
  load
  echo "== gpipm throughput $r/$REPEAT, $QOS_TEXT, ${SECS} s ($BENCH sub|pub --seconds $SECS ${QOS_ARGS[*]})"
  gpipm_throughput "tp-$r"
  gp_runs="$gp_runs $(get "$OUT/tp-$r-sub.txt" tp_mbps)"
  load
  echo "== ddsperf throughput $r/$REPEAT ($DDSPERF -i $DOMAIN ${DDSPERF_K[*]} -D $SECS pub size $SIZE / sub)"
  ddsperf_throughput "ddsperf-tp-$r"
  dd_runs="$dd_runs $dds_mbps"; dd_runs_msgs="$dd_runs_msgs $dds_msgs"; dd_lost_all="$dd_lost_all $dds_lost"
done
tp=$(echo "$gp_runs" | median)
dds_tp_mbps=$(echo "$dd_runs" | median)
dds_tp_msgs=$(echo "$dd_runs_msgs" | median)
# The gpipm run that gave the median, for its counts.
tp_run=1
for r in $(seq 1 "$REPEAT"); do [[ "$(get "$OUT/tp-$r-sub.txt" tp_mbps)" == "$tp" ]] && tp_run=$r; done
load
echo "== gpipm throughput, the publisher serializing into a buffer pool ($BENCH pub ... --buffer-pool)"
PUB_ARGS=(--buffer-pool)
gpipm_throughput tp-pool
PUB_ARGS=()
tp_pool=$(get "$OUT/tp-pool-sub.txt" tp_mbps)

dds_tpm_msgs=nan; dds_tpm_mbps=nan; dds_tpm_lost=nan
if [[ "$MALLOC_RUNS" == 1 ]]; then
  load
  echo "== gpipm throughput with GPIPM_MALLOC_TUNING=0 (glibc's default malloc thresholds)"
  gpipm_throughput tp-untuned GPIPM_MALLOC_TUNING=0
  load
  echo "== ddsperf throughput with gpipm's malloc thresholds (GLIBC_TUNABLES=$GPIPM_MALLOC)"
  ddsperf_throughput ddsperf-tp-malloc GLIBC_TUNABLES="$GPIPM_MALLOC"
  dds_tpm_msgs=$dds_msgs; dds_tpm_mbps=$dds_mbps; dds_tpm_lost=$dds_lost
fi

# ---- 3. inter-process latency -------------------------------------------------------------------------------
gpipm_latency() {  # NAME TYPE [VAR=value...]
  local name=$1 type=$2; shift 2
  bg timeout 60 env "$@" "$BENCH" pong --type "$type" --seconds 50 > "$OUT/$name-pong.txt" 2>&1
  local pong_pid=$!
  timeout 60 env "$@" "$BENCH" ping --type "$type" > "$OUT/$name-ping.txt" 2>&1
  wait "$pong_pid"
  show "$OUT/$name-ping.txt"
}
ddsperf_latency() {  # NAME SIZE MODE(listener|waitset) [VAR=value...]
  local name=$1 size=$2 mode=$3; shift 3
  bg timeout 30 env "$@" "$DDSPERF" -i "$DOMAIN" -D 9 pong "$mode" > "$OUT/$name-pong.txt" 2>&1
  local pong_pid=$!
  sleep 0.3
  timeout 30 env "$@" "$DDSPERF" -i "$DOMAIN" -D 6 ping size "$size" "$mode" > "$OUT/$name-ping.txt" 2>&1
  kill "$pong_pid" 2>/dev/null; wait "$pong_pid" 2>/dev/null
  grep ' mean ' "$OUT/$name-ping.txt" | sed 's/^/    /'
}
# ddsperf prints one latency line per second; its figure is the median over those lines (the first skipped) of
# their 50% (resp. 90%) column, in microseconds.
ddsperf_lat_col() {  # FILE COLUMN(50%|90%)
  awk -v col="$2" '/ mean / { n++; if (n == 1) next
      for (i = 1; i <= NF; i++) if ($i == col) { v = $(i + 1); sub("us", "", v); a[++m] = v } }
    END { if (m == 0) { print "nan"; exit }
          for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (a[j] + 0 < a[i] + 0) { x = a[i]; a[i] = a[j]; a[j] = x }
          printf "%.1f", a[int((m + 1) / 2)] }' "$1" 2>/dev/null || echo nan
}
load
echo "== gpipm latency, ping-pong, round trip / 2 ($BENCH pong|ping --type cloud|string)"
gpipm_latency lat-cloud cloud
gpipm_latency lat-string string
if [[ "$MALLOC_RUNS" == 1 ]]; then
  echo "== gpipm cloud ping-pong with GPIPM_MALLOC_TUNING=0"
  gpipm_latency lat-cloud-untuned cloud GPIPM_MALLOC_TUNING=0
fi
load
echo "== ddsperf latency ($DDSPERF -i $DOMAIN pong MODE / ping size S MODE)"
ddsperf_latency ddsperf-lat-cloud "$SIZE" listener
if [[ "$MALLOC_RUNS" == 1 ]]; then
  ddsperf_latency ddsperf-lat-cloud-malloc "$SIZE" listener GLIBC_TUNABLES="$GPIPM_MALLOC"
fi
ddsperf_latency ddsperf-lat-string 100 listener
ddsperf_latency ddsperf-lat-string-ws 100 waitset

# ---- table --------------------------------------------------------------------------------------------------
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "nan" || b == "nan" || b == 0) print "-"; else printf "%.2f", a / b }'; }
best() { awk -v a="$1" -v b="$2" 'BEGIN { if (b == "nan" || (a != "nan" && a + 0 >= b + 0)) print a; else print b }'; }
meets() {  # VALUE OP LIMIT
  awk -v v="$1" -v op="$2" -v l="$3" 'BEGIN { if (v == "nan" || l == "nan" || v == "-") { print "n/a"; exit }
    ok = (op == "<") ? (v + 0 < l + 0) : (v + 0 >= l + 0); print ok ? "yes" : "NO" }'
}
fmt() { awk -v v="$1" 'BEGIN { if (v == "nan" || v == "") print "nan"; else printf "%.1f", v }'; }
int() { awk -v v="$1" 'BEGIN { if (v == "nan" || v == "") print "nan"; else printf "%d", v }'; }
row() { printf "%-46s %15s %15s %7s  %s\n" "$@"; }

I="$OUT/intra.txt"; T="$OUT/tp-$tp_run-sub.txt"; TU="$OUT/tp-untuned-sub.txt"
tp_untuned=$(get "$TU" tp_mbps)
# The target is judged against ddsperf's better figure (as shipped, or with gpipm's malloc thresholds).
dds_ref=$(best "$dds_tp_mbps" "$dds_tpm_mbps")
tp_ratio=$(ratio "$tp" "$dds_ref")
counts() {  # PUBFILE SUBFILE
  echo "$(int "$(get "$1" tp_pub_sent)")/$(int "$(get "$2" tp_received)")/$(int "$(get "$2" tp_missing)")/$(int "$(get "$2" tp_dropped)")"
}
lat() { fmt "$(get "$OUT/$1-ping.txt" "$2")"; }
dlat() { ddsperf_lat_col "$OUT/$1-ping.txt" "$2"; }

echo
echo "== summary (load at end $(cut -d' ' -f1-3 /proc/loadavg); throughput QoS: $QOS_TEXT)"
row "measure" "gpipm" "ddsperf" "ratio" "target met? / note"
row "intra handover, SingleThreaded, median us" "$(fmt "$(get "$I" intra_single_median_us)")" "-" "-" \
    "$(meets "$(get "$I" intra_single_median_us)" "<" 50) (< 50 us)"
row "intra handover, SingleThreaded, p90/p99 us" \
    "$(fmt "$(get "$I" intra_single_p90_us)")/$(fmt "$(get "$I" intra_single_p99_us)")" "-" "-" ""
row "intra handover, MultiThreaded, median us" "$(fmt "$(get "$I" intra_multi_median_us)")" "-" "-" \
    "$(meets "$(get "$I" intra_multi_median_us)" "<" 50) (< 50 us)"
row "intra handover, MultiThreaded, p90/p99 us" \
    "$(fmt "$(get "$I" intra_multi_p90_us)")/$(fmt "$(get "$I" intra_multi_p99_us)")" "-" "-" ""
row "intra, publish + spin_once same thread, us" "$(fmt "$(get "$I" intra_single_same_thread_median_us)")" "-" "-" \
    "no thread wake-up"
row "ref: copy of the cloud, median us" "$(fmt "$(get "$I" copy_message_median_us)")" "-" "-" \
    "heap block reused"
row "ref: memcpy hot/cold cache, median us" \
    "$(fmt "$(get "$I" copy_memcpy_hot_median_us)")/$(fmt "$(get "$I" copy_memcpy_cold_median_us)")" "-" "-" ""
row "ref: copy into fresh pages, median us" "$(fmt "$(get "$I" copy_fresh_median_us)")" "-" "-" \
    "what faulting in a new 4.9 MB block costs"
row "inter throughput, MB/s (median of $REPEAT)" "$(fmt "$tp")" "$dds_tp_mbps" "$(ratio "$tp" "$dds_tp_mbps")" \
    "$(meets "$tp_ratio" ">=" 0.8) (>= 0.80 of ddsperf's best: $tp_ratio)"
row "  every run, MB/s" "$(echo $gp_runs | tr ' ' '/')" "$(echo $dd_runs | tr ' ' '/')" "" ""
row "inter throughput, Gbit/s" "$(awk -v m="$tp" 'BEGIN { if (m == "nan") print "nan"; else printf "%.1f", m * 8 / 1e3 }')" \
    "$(awk -v m="$dds_tp_mbps" 'BEGIN { if (m == "nan") print "nan"; else printf "%.1f", m * 8 / 1e3 }')" "" ""
row "inter throughput, msg/s" "$(awk -v m="$tp" 'BEGIN { if (m == "nan") print "nan"; else printf "%.1f", m * 1e6 / 4915200 }')" "$dds_tp_msgs" "" ""
row "  sent/received/missing/dropped | lost" "$(counts "$OUT/tp-$tp_run-pub.txt" "$T")" "$(echo $dd_lost_all | tr ' ' '/')" "" \
    "missing: sequence gaps at the subscriber"
row "inter throughput, buffer pool, MB/s" "$(fmt "$tp_pool")" "$dds_tp_mbps" "$(ratio "$tp_pool" "$dds_tp_mbps")" \
    "PublisherOptions{true}: one run"
row "  sent/received/missing/dropped | lost" "$(counts "$OUT/tp-pool-pub.txt" "$OUT/tp-pool-sub.txt")" "" "" ""
if [[ "$MALLOC_RUNS" == 1 ]]; then
  row "inter throughput, malloc swapped, MB/s" "$(fmt "$tp_untuned")" "$dds_tpm_mbps" \
      "$(ratio "$tp_untuned" "$dds_tpm_mbps")" "gpipm: GPIPM_MALLOC_TUNING=0, ddsperf: gpipm's thresholds"
  row "  sent/received/missing/dropped | lost" "$(counts "$OUT/tp-untuned-pub.txt" "$TU")" "$dds_tpm_lost" "" \
      ""
fi
row "latency 4.9 MB cloud, median us" "$(lat lat-cloud lat_cloud_median_us)" "$(dlat ddsperf-lat-cloud 50%)" \
    "$(ratio "$(get "$OUT/lat-cloud-ping.txt" lat_cloud_median_us)" "$(dlat ddsperf-lat-cloud 50%)")" \
    "ddsperf listener mode"
row "latency 4.9 MB cloud, p90 us" "$(lat lat-cloud lat_cloud_p90_us)" "$(dlat ddsperf-lat-cloud 90%)" \
    "$(ratio "$(get "$OUT/lat-cloud-ping.txt" lat_cloud_p90_us)" "$(dlat ddsperf-lat-cloud 90%)")" ""
if [[ "$MALLOC_RUNS" == 1 ]]; then
  row "latency cloud, malloc swapped, median/p90" \
      "$(lat lat-cloud-untuned lat_cloud_median_us)/$(lat lat-cloud-untuned lat_cloud_p90_us)" \
      "$(dlat ddsperf-lat-cloud-malloc 50%)/$(dlat ddsperf-lat-cloud-malloc 90%)" "" \
      "gpipm: GPIPM_MALLOC_TUNING=0, ddsperf: gpipm's thresholds"
fi
row "latency 100 B string, median us" "$(lat lat-string lat_string_median_us)" "$(dlat ddsperf-lat-string 50%)" \
    "$(ratio "$(get "$OUT/lat-string-ping.txt" lat_string_median_us)" "$(dlat ddsperf-lat-string 50%)")" \
    "ddsperf listener mode"
row "latency 100 B string, p90 us" "$(lat lat-string lat_string_p90_us)" "$(dlat ddsperf-lat-string 90%)" \
    "$(ratio "$(get "$OUT/lat-string-ping.txt" lat_string_p90_us)" "$(dlat ddsperf-lat-string 90%)")" ""
row "latency 100 B string vs ddsperf waitset" "$(lat lat-string lat_string_median_us)" \
    "$(dlat ddsperf-lat-string-ws 50%)" \
    "$(ratio "$(get "$OUT/lat-string-ping.txt" lat_string_median_us)" "$(dlat ddsperf-lat-string-ws 50%)")" \
    "ddsperf takes on a woken thread, like gpipm"
