#!/usr/bin/env bash
# Transport benchmark: gpipm intra-process handover, inter-process throughput and latency for 640x480 x/y/z/rgb
# clouds (4 915 200 bytes), beside ddsperf on the same sample size, DDS configuration and domain.
#
#   GPIPM_BENCH_BIN_DIR   directory holding transport_bench (default: next to this script, else
#                         <prefix>/lib/gpipm_benchmarks for each prefix of CMAKE_PREFIX_PATH)
#   GPIPM_BENCH_DOMAIN    DDS domain for every process (default 220)
#   CYCLONEDDS_URI        DDS configuration (default: the workspace's config/cyclonedds.xml, else the one installed
#                         with gpipm_runtime); gpipm and ddsperf both read it
#   GPIPM_BENCH_SECONDS   throughput run length per tool (default 10)
#   GPIPM_BENCH_DEPTH     history depth for the throughput run, or "all" for keep-all (default 8, see README.md)
#   GPIPM_BENCH_MALLOC    1 (default): also run gpipm's cloud transfers with GPIPM_MALLOC_TUNING=0, i.e. without
#                         the runtime's malloc tuning (README.md, findings), 0: skip those rows
#   GPIPM_BENCH_DDSPERF_WAITSET  1 (default): also run ddsperf's subscriber in waitset mode, 0: skip
#   GPIPM_BENCH_OUT       directory for the raw outputs (default: a new directory under /tmp)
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
unset ROS_DOMAIN_ID
SECS=${GPIPM_BENCH_SECONDS:-10}
DEPTH=${GPIPM_BENCH_DEPTH:-8}
UNTUNED=${GPIPM_BENCH_MALLOC:-1}
DDSPERF_WAITSET=${GPIPM_BENCH_DDSPERF_WAITSET:-1}
OUT=${GPIPM_BENCH_OUT:-$(mktemp -d /tmp/gpipm-bench-transport.XXXXXX)}
mkdir -p "$OUT"
SIZE=4915200

if [[ "$DEPTH" == all ]]; then
  QOS_ARGS=(--keep-all); DDSPERF_K=(-k all); QOS_TEXT="reliable keep-all"
else
  QOS_ARGS=(--depth "$DEPTH"); DDSPERF_K=(-k "$DEPTH"); QOS_TEXT="reliable keep-last $DEPTH"
fi

# Everything started in the background is remembered and ended on exit, by pid.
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
echo "# transport benchmark  $(date -Is)  host $(hostname)  $(nproc) cores  load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# bench $BENCH"
echo "# ddsperf $DDSPERF, domain $DOMAIN, CYCLONEDDS_URI=$CYCLONEDDS_URI"
echo "# rmem_max $(sysctl -n net.core.rmem_max) wmem_max $(sysctl -n net.core.wmem_max); raw outputs in $OUT"

get() {  # get FILE KEY -> value of "RESULT KEY=value"
  local v
  v=$(grep -h "^RESULT $2=" "$1" 2>/dev/null | tail -n1 | cut -d= -f2)
  echo "${v:-nan}"
}
show() { grep -v '^RESULT ' "$1" | grep -v '^# domain' | sed 's/^/    /'; }

# ---- 1. intra-process ---------------------------------------------------------------------------------------
load() { echo "# load $(cut -d' ' -f1-3 /proc/loadavg)"; }
load
echo "== intra-process handover ($BENCH intra)"
timeout 60 "$BENCH" intra > "$OUT/intra.txt" 2>&1 || echo "    intra FAILED (exit $?)"
show "$OUT/intra.txt"

# ---- 2. inter-process throughput ----------------------------------------------------------------------------
gpipm_throughput() {  # NAME [env assignments...]
  local name=$1; shift
  bg timeout $((SECS + 50)) env "$@" "$BENCH" sub --seconds "$SECS" "${QOS_ARGS[@]}" > "$OUT/$name-sub.txt" 2>&1
  local sub_pid=$!
  sleep 0.5
  timeout $((SECS + 40)) env "$@" "$BENCH" pub --seconds "$SECS" "${QOS_ARGS[@]}" > "$OUT/$name-pub.txt" 2>&1
  wait "$sub_pid"
  show "$OUT/$name-pub.txt"; show "$OUT/$name-sub.txt"
}
load
echo "== inter-process throughput, $QOS_TEXT, ${SECS} s ($BENCH sub|pub --seconds $SECS ${QOS_ARGS[*]})"
gpipm_throughput tp
if [[ "$UNTUNED" == 1 ]]; then
  echo "== the same with GPIPM_MALLOC_TUNING=0 (glibc's default malloc thresholds)"
  gpipm_throughput tp-untuned GPIPM_MALLOC_TUNING=0
fi

ddsperf_throughput() {  # NAME [waitset] -> sets dds_msgs, dds_mbps, dds_lost
  local name=$1 mode=${2:-}
  bg timeout $((SECS + 30)) "$DDSPERF" -i "$DOMAIN" "${DDSPERF_K[@]}" -D $((SECS + 4)) sub $mode \
    > "$OUT/$name-sub.txt" 2>&1
  local dsub=$!
  sleep 0.5
  timeout $((SECS + 30)) "$DDSPERF" -i "$DOMAIN" "${DDSPERF_K[@]}" -D "$SECS" pub size "$SIZE" \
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
          printf "%.3f %d\n", (c[n-1] - c[1]) / (t[n-1] - t[1]), lost }' "$OUT/$name-sub.txt")"
  dds_mbps=$(awk -v m="$dds_msgs" -v s="$SIZE" 'BEGIN { if (m == "nan") print "nan"; else printf "%.1f", m * s / 1e6 }')
  echo "    ddsperf steady: $dds_msgs msg/s = $dds_mbps MB/s, lost $dds_lost (cumulative)"
}
load
echo "== ddsperf throughput ($DDSPERF -i $DOMAIN ${DDSPERF_K[*]} -D $SECS pub size $SIZE / sub), listener (default)"
ddsperf_throughput ddsperf
dds_mbps_listener=$dds_mbps; dds_msgs_listener=$dds_msgs; dds_lost_listener=$dds_lost
dds_mbps_ws=nan
if [[ "$DDSPERF_WAITSET" == 1 ]]; then
  echo "== ddsperf throughput, subscriber in waitset mode (a thread wakes up and takes, as gpipm's executor does)"
  ddsperf_throughput ddsperf-ws waitset
  dds_mbps_ws=$dds_mbps
fi
dds_mbps=$dds_mbps_listener; dds_msgs=$dds_msgs_listener; dds_lost=$dds_lost_listener

# ---- 3. inter-process latency -------------------------------------------------------------------------------
gpipm_latency() {  # NAME TYPE [env assignments...]
  local name=$1 type=$2; shift 2
  bg timeout 60 env "$@" "$BENCH" pong --type "$type" --seconds 50 > "$OUT/$name-pong.txt" 2>&1
  local pong_pid=$!
  timeout 60 env "$@" "$BENCH" ping --type "$type" > "$OUT/$name-ping.txt" 2>&1
  wait "$pong_pid"
  show "$OUT/$name-ping.txt"
}
ddsperf_latency() {  # NAME SIZE [waitset]
  local name=$1 size=$2 mode=${3:-}
  bg timeout 30 "$DDSPERF" -i "$DOMAIN" -D 9 pong $mode > "$OUT/$name-pong.txt" 2>&1
  local pong_pid=$!
  sleep 0.3
  timeout 30 "$DDSPERF" -i "$DOMAIN" -D 6 ping size "$size" $mode > "$OUT/$name-ping.txt" 2>&1
  kill "$pong_pid" 2>/dev/null; wait "$pong_pid" 2>/dev/null
  grep ' mean ' "$OUT/$name-ping.txt" | sed 's/^/    /'
}
# ddsperf prints one latency line per second; the figure is the median over those lines (first one skipped)
# of their 50% (resp. 90%) column, in microseconds.
ddsperf_lat_col() {  # FILE COLUMN(50%|90%)
  awk -v col="$2" '/ mean / { n++; if (n == 1) next
      for (i = 1; i <= NF; i++) if ($i == col) { v = $(i + 1); sub("us", "", v); a[++m] = v } }
    END { if (m == 0) { print "nan"; exit }
          for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (a[j] + 0 < a[i] + 0) { x = a[i]; a[i] = a[j]; a[j] = x }
          printf "%.1f", a[int((m + 1) / 2)] }' "$1"
}
load
echo "== inter-process latency, ping-pong, round trip / 2 ($BENCH ping|pong --type cloud|string)"
gpipm_latency lat-cloud cloud
gpipm_latency lat-string string
if [[ "$UNTUNED" == 1 ]]; then
  echo "== the cloud ping-pong with GPIPM_MALLOC_TUNING=0"
  gpipm_latency lat-cloud-untuned cloud GPIPM_MALLOC_TUNING=0
fi
echo "== ddsperf latency ($DDSPERF -i $DOMAIN ping size S [waitset] / pong [waitset]), listener mode (default)"
ddsperf_latency ddsperf-lat-cloud "$SIZE"
ddsperf_latency ddsperf-lat-string 100
echo "== ddsperf latency, waitset mode (a thread wakes up and takes, as gpipm's executor does)"
ddsperf_latency ddsperf-lat-cloud-ws "$SIZE" waitset
ddsperf_latency ddsperf-lat-string-ws 100 waitset

# ---- table --------------------------------------------------------------------------------------------------
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "nan" || b == "nan" || b == 0) print "-"; else printf "%.2f", a / b }'; }
meets() {  # VALUE OP LIMIT
  awk -v v="$1" -v op="$2" -v l="$3" 'BEGIN { if (v == "nan" || l == "nan" || v == "-") { print "n/a"; exit }
    ok = (op == "<") ? (v + 0 < l + 0) : (v + 0 >= l + 0); print ok ? "yes" : "NO" }'
}
row() { printf "%-48s %14s %14s %8s  %s\n" "$@"; }

I="$OUT/intra.txt"; T="$OUT/tp-sub.txt"; TU="$OUT/tp-untuned-sub.txt"
tp=$(get "$T" tp_mbps); tp_untuned=$(get "$TU" tp_mbps)
tp_ratio=$(ratio "$tp" "$dds_mbps"); tp_untuned_ratio=$(ratio "$tp_untuned" "$dds_mbps")
dlc50=$(ddsperf_lat_col "$OUT/ddsperf-lat-cloud-ping.txt" 50%); dlc90=$(ddsperf_lat_col "$OUT/ddsperf-lat-cloud-ping.txt" 90%)
dls50=$(ddsperf_lat_col "$OUT/ddsperf-lat-string-ping.txt" 50%); dls90=$(ddsperf_lat_col "$OUT/ddsperf-lat-string-ping.txt" 90%)
wlc50=$(ddsperf_lat_col "$OUT/ddsperf-lat-cloud-ws-ping.txt" 50%)
wls50=$(ddsperf_lat_col "$OUT/ddsperf-lat-string-ws-ping.txt" 50%)
fmt() { awk -v v="$1" 'BEGIN { if (v == "nan" || v == "") print "nan"; else printf "%.1f", v }'; }

echo
echo "== summary (load at end $(cut -d' ' -f1-3 /proc/loadavg); QoS for throughput: $QOS_TEXT)"
row "measure" "gpipm" "ddsperf" "ratio" "target met?"
row "intra handover, SingleThreaded, median us" "$(fmt "$(get "$I" intra_single_median_us)")" "-" "-" \
    "$(meets "$(get "$I" intra_single_median_us)" "<" 50) (< 50 us)"
row "intra handover, SingleThreaded, p90 / p99 us" \
    "$(fmt "$(get "$I" intra_single_p90_us)") / $(fmt "$(get "$I" intra_single_p99_us)")" "-" "-" ""
row "intra handover, MultiThreaded, median us" "$(fmt "$(get "$I" intra_multi_median_us)")" "-" "-" \
    "$(meets "$(get "$I" intra_multi_median_us)" "<" 50) (< 50 us)"
row "intra handover, MultiThreaded, p90 / p99 us" \
    "$(fmt "$(get "$I" intra_multi_p90_us)") / $(fmt "$(get "$I" intra_multi_p99_us)")" "-" "-" ""
row "intra, publish+spin_once same thread, median us" "$(fmt "$(get "$I" intra_single_same_thread_median_us)")" \
    "-" "-" ""
row "reference: copy of the cloud, median us" "$(fmt "$(get "$I" copy_message_median_us)")" "-" "-" \
    "what a copying handover would add (heap block reused)"
row "reference: memcpy hot / cold cache, median us" \
    "$(fmt "$(get "$I" copy_memcpy_hot_median_us)") / $(fmt "$(get "$I" copy_memcpy_cold_median_us)")" "-" "-" ""
row "reference: copy into fresh pages, median us" "$(fmt "$(get "$I" copy_fresh_median_us)")" "-" "-" \
    "page faults: what a newly mapped 4.9 MB block costs"
row "inter throughput, MB/s" "$(fmt "$tp")" "$dds_mbps" "$tp_ratio" "$(meets "$tp_ratio" ">=" 0.8) (>= 0.80)"
if [[ "$DDSPERF_WAITSET" == 1 ]]; then
  row "inter throughput vs ddsperf sub waitset, MB/s" "$(fmt "$tp")" "$dds_mbps_ws" "$(ratio "$tp" "$dds_mbps_ws")" \
      "reference only"
fi
row "inter throughput, Gbit/s" "$(fmt "$(get "$T" tp_gbps)")" \
    "$(awk -v m="$dds_mbps" 'BEGIN { if (m == "nan") print "nan"; else printf "%.2f", m * 8 / 1e3 }')" "" ""
row "inter throughput, msg/s" "$(fmt "$(get "$T" tp_msgs_per_s)")" "$dds_msgs" "" ""
row "  sent / received / missing / dropped" \
    "$(get "$OUT/tp-pub.txt" tp_pub_sent | cut -d. -f1)/$(get "$T" tp_received | cut -d. -f1)/$(get "$T" tp_missing | cut -d. -f1)/$(get "$T" tp_dropped | cut -d. -f1)" \
    "lost $dds_lost" "" "missing = sequence gaps seen by the subscriber"
if [[ "$UNTUNED" == 1 ]]; then
  row "inter throughput, GPIPM_MALLOC_TUNING=0, MB/s" "$(fmt "$tp_untuned")" "$dds_mbps" "$tp_untuned_ratio" \
      "without the runtime's malloc tuning"
  row "  sent / received / missing / dropped" \
      "$(get "$OUT/tp-untuned-pub.txt" tp_pub_sent | cut -d. -f1)/$(get "$TU" tp_received | cut -d. -f1)/$(get "$TU" tp_missing | cut -d. -f1)/$(get "$TU" tp_dropped | cut -d. -f1)" \
      "" "" ""
fi
lc=$(get "$OUT/lat-cloud-ping.txt" lat_cloud_median_us)
ls_=$(get "$OUT/lat-string-ping.txt" lat_string_median_us)
row "latency 4.9 MB cloud, median us" "$(fmt "$lc")" "$dlc50" "$(ratio "$lc" "$dlc50")" \
    "ddsperf waitset mode: $wlc50"
row "latency 4.9 MB cloud, p90 us" "$(fmt "$(get "$OUT/lat-cloud-ping.txt" lat_cloud_p90_us)")" "$dlc90" \
    "$(ratio "$(get "$OUT/lat-cloud-ping.txt" lat_cloud_p90_us)" "$dlc90")" ""
if [[ "$UNTUNED" == 1 ]]; then
  lcu=$(get "$OUT/lat-cloud-untuned-ping.txt" lat_cloud_median_us)
  lcu90=$(get "$OUT/lat-cloud-untuned-ping.txt" lat_cloud_p90_us)
  row "latency cloud, MALLOC_TUNING=0, median/p90 us" "$(fmt "$lcu") / $(fmt "$lcu90")" "$dlc50 / $dlc90" \
      "$(ratio "$lcu" "$dlc50")" "without the runtime's malloc tuning"
fi
row "latency 100 B string, median us" "$(fmt "$ls_")" "$dls50" "$(ratio "$ls_" "$dls50")" \
    "ddsperf waitset mode: $wls50"
row "latency 100 B string, p90 us" "$(fmt "$(get "$OUT/lat-string-ping.txt" lat_string_p90_us)")" "$dls90" \
    "$(ratio "$(get "$OUT/lat-string-ping.txt" lat_string_p90_us)" "$dls90")" ""
