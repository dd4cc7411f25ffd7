#!/usr/bin/env bash
# Builds the libFuzzer targets of bench/fuzz with clang++-14 (the readers' own sources, compiled with the fuzzer's
# instrumentation; Debian libraries linked as they are) and runs each for FUZZ_SECONDS (default 600) from its
# seed corpus in corpus/<target>/, one at a time. Prints per target: executions, cov/ft, crashes found; crashing
# inputs go to crashes/<target>/. Nothing here is built or run by colcon or CI.
#   bench/fuzz/run.sh [TARGET...]        (default: every target)
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
src=$root/src
seconds=${FUZZ_SECONDS:-600}
out=${FUZZ_BUILD_DIR:-/tmp/gpipm_fuzz_build}
cxx=${CXX_FUZZ:-clang++-14}
mkdir -p "$out"

# target: sources (relative to src/) and libraries
declare -A sources libs
sources[pcd_check]="gpipm_perception/src/cloud_io.cpp"
libs[pcd_check]="$(pkg-config --libs pcl_io-1.13 2>/dev/null || echo -lpcl_io -lpcl_common)"
sources[parameter_file]="gpipm_runtime/src/parameter_file.cpp gpipm_runtime/src/parameter_value.cpp"
libs[parameter_file]="-lyaml-cpp"
sources[component_parameters]="gpipm_runtime/src/component_parameters.cpp gpipm_runtime/src/parameter_value.cpp
  gpipm_runtime/src/parameter_store.cpp gpipm_runtime/src/suggestion.cpp"
libs[component_parameters]="-lyaml-cpp"
sources[launch_file]="gpipm_container/src/launch_description.cpp gpipm_container/src/substitution.cpp
  gpipm_runtime/src/parameter_file.cpp gpipm_runtime/src/parameter_value.cpp"
libs[launch_file]="-lyaml-cpp"
sources[csv_dataset]="gpipm_learning/src/csv_dataset.cpp gpipm_learning/src/dataset.cpp"
libs[csv_dataset]="-lz"
sources[handeye_yaml]="gpipm_calibration/src/handeye_dataset.cpp gpipm_calibration/src/camera_info_yaml.cpp
  gpipm_calibration/src/calibration_target.cpp gpipm_calibration/src/camera_info.cpp
  gpipm_calibration/src/nearest_name.cpp gpipm_calibration/src/pose_conversions.cpp
  gpipm_calibration/src/corner_refinement.cpp"
libs[handeye_yaml]="-lyaml-cpp $(pkg-config --libs opencv4)"
sources[cdr_decoder]="gpipm_bag/src/export/cdr_decoder.cpp gpipm_bag/src/export/omgidl_schema.cpp
  gpipm_bag/src/export/message_schema.cpp"
# the IDL front end (libidl through gpipm_interfaces's walk), linked as built
libs[cdr_decoder]="-L$root/install/gpipm_interfaces/lib -Wl,-rpath,$root/install/gpipm_interfaces/lib -lgpipm_idl_model"
all_targets="pcd_check parameter_file component_parameters launch_file csv_dataset handeye_yaml cdr_decoder"

includes() {
  local d
  for d in "$src"/*/include "$root"/install/*/include; do printf -- '-I%s ' "$d"; done
  for d in "$root"/install/*/include/*/; do printf -- '-I%s ' "$d"; done
  printf -- '-I%s -I%s ' /usr/include/eigen3 /usr/include/pcl-1.13
  pkg-config --cflags opencv4
}

build() {
  local t=$1 files=() f
  for f in ${sources[$t]}; do files+=("$src/$f"); done
  # shellcheck disable=SC2046
  $cxx -std=c++17 -O1 -g -w -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I"$here" $(includes) \
    -I"$src/$(dirname "$(dirname "${sources[$t]%% *}")")/src" "$here/fuzz_$t.cpp" "${files[@]}" \
    -o "$out/fuzz_$t" ${libs[$t]} 2>"$out/build_$t.log"
}

run() {
  local t=$1 log=$out/run_$t.log
  mkdir -p "$here/crashes/$t" "$out/corpus/$t"
  # fuzz into a scratch copy of the seeds so the committed corpus stays small
  cp -n "$here/corpus/$t/"* "$out/corpus/$t/" 2>/dev/null
  local before
  before=$(find "$here/crashes/$t" -type f | wc -l)
  mkdir -p "$out/tmp"
  TMPDIR=$out/tmp UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 "$out/fuzz_$t" "$out/corpus/$t" -max_total_time="$seconds" -max_len=8192 \
    -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$here/crashes/$t/" >"$log" 2>&1
  local execs cov ft crashes
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}')
  cov=$(grep -E '^#[0-9]+' "$log" | grep -o 'cov: [0-9]*' | tail -1 | awk '{print $2}')
  ft=$(grep -E '^#[0-9]+' "$log" | grep -o 'ft: [0-9]*' | tail -1 | awk '{print $2}')
  crashes=$(( $(find "$here/crashes/$t" -type f | wc -l) - before ))  # new this run
  printf '%-22s %12s %8s %8s %8s\n' "$t" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$crashes"
  grep -m1 -E 'ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|runtime error|terminate called' "$log" |
    sed 's/^/    /'
}

targets=${*:-$all_targets}
printf '%-22s %12s %8s %8s %8s\n' target executions cov ft crashes
for t in $targets; do
  if ! build "$t"; then echo "$t: build failed, see $out/build_$t.log"; continue; fi
  run "$t"
done
