#!/usr/bin/env bash
# The MCAP reader's libFuzzer target (built by gpipm_bag when clang++ is installed) for longer than the test
# suite's 30 s: SECONDS (default 600) from a corpus in DIR (seeded with valid files; kept between runs).
#   source install/setup.bash; bench/bag/fuzz_run.sh [SECONDS] [DIR]
set -euo pipefail
seconds=${1:-600}
corpus=${2:-/tmp/gpipm_fuzz_corpus}
fuzzer=""
IFS=: read -ra prefixes <<< "${COLCON_PREFIX_PATH:-}"
for p in "${prefixes[@]}"; do
  for candidate in "$p/gpipm_bag/lib/gpipm_bag/fuzz_mcap_reader" "$p/lib/gpipm_bag/fuzz_mcap_reader"; do
    [[ -x "$candidate" ]] && fuzzer="$candidate"
  done
done
[[ -n "$fuzzer" ]] || { echo "fuzz_mcap_reader not installed (needs clang++ at build time; source install/setup.bash)" >&2; exit 1; }
mkdir -p "$corpus"
seeder="$(dirname "$fuzzer")/make_fuzz_seeds"
[[ -x "$seeder" && -z "$(ls -A "$corpus")" ]] && "$seeder" "$corpus"
echo "# fuzzing McapReader and recover for ${seconds} s from $corpus"
"$fuzzer" "$corpus" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -print_final_stats=1 2>&1 |
  grep -E "^#[0-9]+.*(pulse|DONE)|stat::number_of_executed_units|stat::peak_rss|ERROR|SUMMARY" | tail -6
