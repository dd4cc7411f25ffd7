#!/usr/bin/env bash
# Fit benchmark: our multi-class GP against scikit-learn's one-vs-rest GaussianProcessClassifier on 500 training
# points of 256 dimensions and 10 classes (digits upsampled to 16x16 by digits256.py; the other 1297 digits are
# the test set). Prints fit time with hyper-parameter optimisation, prediction time, accuracy and NLPP side by
# side, best of GPIPM_FIT_REPEAT runs for the times (default 1; accuracy is the same every run).
#
#   GPIPM_BENCH_BIN_DIR   directory holding learning_fit_bench (default: next to this script, else
#                         <prefix>/lib/gpipm_benchmarks for each prefix of CMAKE_PREFIX_PATH)
#   GPIPM_DATA            shared data folder (default: ../shared/data beside the workspace)
#   GPIPM_FIT_RESTARTS    scikit-learn's n_restarts_optimizer (default 0, its own default)
#   GPIPM_BENCH_OUT       directory for the data and raw outputs (default: a new directory under /tmp)
# About 1-2 minutes, most of it scikit-learn's fit.
set -u
script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

find_bin() {
  if [[ -n "${GPIPM_BENCH_BIN_DIR:-}" ]]; then echo "$GPIPM_BENCH_BIN_DIR/learning_fit_bench"; return; fi
  if [[ -x "$script_dir/learning_fit_bench" ]]; then echo "$script_dir/learning_fit_bench"; return; fi
  local IFS=:
  for prefix in ${CMAKE_PREFIX_PATH:-} ${COLCON_PREFIX_PATH:-}; do
    for d in "$prefix/lib/gpipm_benchmarks" "$prefix/gpipm_benchmarks/lib/gpipm_benchmarks"; do
      [[ -x "$d/learning_fit_bench" ]] && { echo "$d/learning_fit_bench"; return; }
    done
  done
}
bench=$(find_bin)
if [[ -z "$bench" || ! -x "$bench" ]]; then
  echo "fit_run.sh: learning_fit_bench not found; set GPIPM_BENCH_BIN_DIR or source the install" >&2
  exit 2
fi
# The Python helpers sit beside this script, in bench/learning and in lib/gpipm_benchmarks alike.
helpers=$script_dir
data_dir=${GPIPM_DATA:-$script_dir/../../../shared/data}
digits="$data_dir/classification/digits.csv.gz"
if [[ ! -f "$digits" ]]; then
  echo "fit_run.sh: $digits not found; set GPIPM_DATA to the shared data folder" >&2
  exit 2
fi
if ! /usr/bin/python3 -c 'import sklearn, scipy' 2>/dev/null; then
  echo "fit_run.sh: /usr/bin/python3 cannot import sklearn and scipy; install Debian's python3-sklearn" >&2
  exit 2
fi
out=${GPIPM_BENCH_OUT:-$(mktemp -d /tmp/gpipm_fit_bench.XXXXXX)}
mkdir -p "$out"
repeat=${GPIPM_FIT_REPEAT:-1}
restarts=${GPIPM_FIT_RESTARTS:-0}

echo "# data: $digits -> $out/{train,test}.csv"
/usr/bin/python3 "$helpers/digits256.py" "$digits" "$out" || exit 1

field() { sed -n "s/.* $2=\([^ ]*\).*/\1/p" <<<" ${1#result }"; }
best_of() {  # best_of NAME COMMAND...: runs COMMAND $repeat times, keeps the result line with the lowest fit_s
  local name=$1; shift
  local best="" line
  for ((i = 1; i <= repeat; i++)); do
    echo "== $name run $i/$repeat (load $(cut -d' ' -f1-3 /proc/loadavg))" >&2
    line=$("$@" 2>>"$out/$name.log" | grep '^result ' | tail -1)
    [[ -z "$line" ]] && { echo "$name failed; see $out/$name.log" >&2; tail -5 "$out/$name.log" >&2; exit 1; }
    echo "   $line" >&2
    if [[ -z "$best" ]] || awk -v a="$(field "$line" fit_s)" -v b="$(field "$best" fit_s)" 'BEGIN{exit !(a<b)}'; then
      best=$line
    fi
  done
  echo "$best"
}
ours=$(best_of gpipm "$bench" "$out/train.csv" "$out/test.csv" --quiet) || exit 1
theirs=$(best_of sklearn /usr/bin/python3 "$helpers/fit_sklearn.py" "$out/train.csv" "$out/test.csv" \
         --restarts "$restarts") || exit 1

printf '\n== summary: 500 x 256, 10 classes (digits 16x16), test set 1297 (load at end %s)\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-34s %12s %14s %8s  %s\n' measure gpipm scikit-learn ratio note
row() { printf '%-34s %12s %14s %8s  %s\n' "$1" "$2" "$3" "$(awk -v a="$2" -v b="$3" 'BEGIN{printf "%.1fx", b/a}')" "$4"; }
row "fit with hyper-parameters, s" "$(field "$ours" fit_s)" "$(field "$theirs" fit_s)" \
    "target < 5 s and >= 10x faster; sklearn restarts $restarts"
row "predict 1297 points, s" "$(field "$ours" predict_s)" "$(field "$theirs" predict_s)" "ours: softmax of the latent mean"
printf '%-34s %12s %14s %8s  %s\n' "test accuracy" "$(field "$ours" accuracy)" "$(field "$theirs" accuracy)" - "target: ours >= theirs"
printf '%-34s %12s %14s %8s  %s\n' "test NLPP" "$(field "$ours" nlpp)" "$(field "$theirs" nlpp)" - "lower is better"
echo "ours: theta (log a^2, log b) = ($(field "$ours" log_signal_variance), $(field "$ours" log_length_scale)), $(field "$ours" evaluations) evaluations, BLAS kernel $(field "$ours" blas_kernel)"
